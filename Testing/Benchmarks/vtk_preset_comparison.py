#!/usr/bin/python3
"""A 3D Slicer preset rendered by VTK's vtkFixedPointVolumeRayCastMapper (Slicer's CPU renderer)
and by tfad, side by side (docs/TransferFunctionFormat.md).

Both get the same volume (an image file of modality values), the preset's opacity and colour
points, shade, ambient, diffuse, specular and specular power, tfad's default orbit camera, step
0.5 mm. Writes vtk-NAME.png and tfad-NAME.png into --out and prints their ΔE_RMS (CIELUV, as
tfad diff) and mean ΔE over the pixels either renderer covers. Run under xvfb-run with Debian's
python3-vtk9 (scripts/setup.sh --benchmarks installs both):

  xvfb-run -a /usr/bin/python3 Testing/Benchmarks/vtk_preset_comparison.py --tfad build/Applications/tfad/tfad \\
      --volume chest.mha --presets presets.xml --out DIR CT-Chest-Vessels CT-Bone
"""
import argparse
import math
import os
import re
import subprocess
import sys

import vtk

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vtk_comparison import orbit_camera  # noqa: E402  the camera both renderers share


def preset(presets, name):
    """The numbers of a VolumeProperty of a presets.xml."""
    with open(presets) as f:
        match = re.search(r'<VolumeProperty[^>]*\bname="%s"[^>]*>' % re.escape(name), f.read())
    if not match:
        sys.exit(f"vtk_preset_comparison: no preset {name} in {presets}")
    element = match.group(0)

    def values(attribute):
        return [float(v) for v in re.search(r'\b%s="([^"]*)"' % attribute, element).group(1).split()[1:]]

    def number(attribute, default):
        found = re.search(r'\s%s="([^"]*)"' % attribute, element)
        return float(found.group(1)) if found else default

    return {"opacity": values("scalarOpacity"), "color": values("colorTransfer"), "shade": number("shade", 0),
            "ambient": number("ambient", 0.1), "diffuse": number("diffuse", 0.7), "specular": number("specular", 0.2),
            "specularPower": number("specularPower", 10)}


def render_vtk(volume, p, size, path):
    reader = vtk.vtkMetaImageReader() if volume.endswith((".mha", ".mhd")) else vtk.vtkNrrdReader()
    reader.SetFileName(volume)
    reader.Update()
    opacity = vtk.vtkPiecewiseFunction()
    for k in range(0, len(p["opacity"]), 2):
        opacity.AddPoint(p["opacity"][k], p["opacity"][k + 1])
    color = vtk.vtkColorTransferFunction()
    for k in range(0, len(p["color"]), 4):
        color.AddRGBPoint(*p["color"][k:k + 4])
    prop = vtk.vtkVolumeProperty()
    prop.SetScalarOpacity(opacity)
    prop.SetColor(color)
    prop.SetInterpolationTypeToLinear()
    if p["shade"]:
        prop.ShadeOn()
        prop.SetAmbient(p["ambient"])
        prop.SetDiffuse(p["diffuse"])
        prop.SetSpecular(p["specular"])
        prop.SetSpecularPower(p["specularPower"])
    mapper = vtk.vtkFixedPointVolumeRayCastMapper()
    mapper.SetInputConnection(reader.GetOutputPort())
    mapper.AutoAdjustSampleDistancesOff()
    mapper.SetSampleDistance(0.5)
    mapper.SetImageSampleDistance(1.0)
    actor = vtk.vtkVolume()
    actor.SetMapper(mapper)
    actor.SetProperty(prop)
    renderer = vtk.vtkRenderer()
    renderer.AddVolume(actor)
    renderer.SetActiveCamera(orbit_camera(reader.GetOutput()))
    renderer.SetBackground(0, 0, 0)
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(size, size)
    window.AddRenderer(renderer)
    window.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.Update()
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()


def srgb8_to_luv(r, g, b):
    """CIELUV (D65 white) of an 8-bit sRGB colour."""
    def linear(c):
        c /= 255.0
        return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4
    r, g, b = linear(r), linear(g), linear(b)
    x = 0.4124 * r + 0.3576 * g + 0.1805 * b
    y = 0.2126 * r + 0.7152 * g + 0.0722 * b
    z = 0.0193 * r + 0.1192 * g + 0.9505 * b
    white_u, white_v = 0.19784, 0.46834
    lightness = 116 * y ** (1 / 3) - 16 if y > 216 / 24389 else 24389 / 27 * y
    d = x + 15 * y + 3 * z
    u, v = (4 * x / d, 9 * y / d) if d > 0 else (white_u, white_v)
    return lightness, 13 * lightness * (u - white_u), 13 * lightness * (v - white_v)


def rgb_pixels(path):
    reader = vtk.vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    data = image.GetPointData().GetScalars()
    n, components = data.GetNumberOfTuples(), data.GetNumberOfComponents()
    return [tuple(data.GetComponent(i, c) for c in range(3)) for i in range(n)], image.GetDimensions()


def compare(vtk_png, tfad_png):
    """ΔE_RMS and mean ΔE over the pixels that are not background (black) in either image."""
    a, size_a = rgb_pixels(vtk_png)
    b, size_b = rgb_pixels(tfad_png)
    if size_a != size_b:
        sys.exit(f"vtk_preset_comparison: {vtk_png} and {tfad_png} differ in size")
    # VTK's image rows run bottom-up, a PNG's top-down: vtkPNGReader flips both alike.
    squares, total, count = 0.0, 0.0, 0
    for p, q in zip(a, b):
        if max(p) == 0 and max(q) == 0:
            continue
        e = math.dist(srgb8_to_luv(*p), srgb8_to_luv(*q))
        squares += e * e
        total += e
        count += 1
    return math.sqrt(squares / count), total / count, count


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--tfad", required=True)
    parser.add_argument("--volume", required=True, help="image file of modality values (.mha or .nrrd)")
    parser.add_argument("--presets", required=True, help="a 3D Slicer presets.xml")
    parser.add_argument("--out", required=True)
    parser.add_argument("--size", type=int, default=384)
    parser.add_argument("names", nargs="+")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    for name in args.names:
        render_vtk(args.volume, preset(args.presets, name), args.size, os.path.join(args.out, f"vtk-{name}.png"))
        subprocess.run([args.tfad, "render", args.volume, "--tf", f"{args.presets}:{name}", "--width", str(args.size),
                        "--height", str(args.size), "--force", "-o", os.path.join(args.out, f"tfad-{name}.png")],
                       check=True, stdout=subprocess.DEVNULL)
        rms, mean, pixels = compare(os.path.join(args.out, f"vtk-{name}.png"), os.path.join(args.out, f"tfad-{name}.png"))
        print(f"{name}: {args.out}/vtk-{name}.png, {args.out}/tfad-{name}.png: ΔE_RMS {rms:.2f}, mean ΔE {mean:.2f} "
              f"over {pixels} pixels")


if __name__ == "__main__":
    main()
