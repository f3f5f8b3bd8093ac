#!/usr/bin/python3
"""Frame time of TFAD's ray caster against VTK's vtkFixedPointVolumeRayCastMapper, side by side.

Both render the same volume (the .tfad's lossless voxels, written as MetaImage for VTK), the
same TF (opacity per mm: VTK's scalar opacity with unit distance 1 mm), the same orthographic
camera (tfad's default orbit: from the front, zoom 1), 512 x 512 pixels, step 0.5 mm, 2 threads,
unshaded and shaded. Contenders run in alternating rounds (VTK, TFAD full, TFAD Fast 15:1,
VTK, ...): a load spike hits all alike. VTK's frame is one Render() of a pipeline that has
rendered once before (its min/max structures built); TFAD's is the ray cast that `tfad
render` reports ("rendered ... in N ms"), selection and decoding excluded, as VTK's reading.

Run under xvfb-run with Debian's python3-vtk9 (scripts/setup.sh --benchmarks installs both);
scripts/benchmark-vtk.sh does all of it. Prints per case the medians, min-max, the ratios of
medians and the load average before and after.
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import time

import vtk

SKULL_TF = {"name": "skull", "color": [[100, 0.9, 0.6, 0.4], [1000, 1, 1, 0.95]],
            "opacity": [[60, 0], [120, 0.05], [300, 0.3], [800, 0.9]]}


def run(command):
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if result.returncode != 0:
        sys.exit(f"vtk_comparison: {' '.join(command)} failed:\n{result.stderr}")
    return result.stdout


def load_average():
    with open("/proc/loadavg") as f:
        return " ".join(f.read().split()[:3])


def orbit_camera(image):
    """tfad's Camera::Orbit(az 0, el 0, zoom 1): centre of the voxel centres, eye in front (-y)."""
    origin, spacing, size = image.GetOrigin(), image.GetSpacing(), image.GetDimensions()
    centre = [origin[a] + 0.5 * (size[a] - 1) * spacing[a] for a in range(3)]
    radius = 0.5 * sum((size[a] * spacing[a]) ** 2 for a in range(3)) ** 0.5
    camera = vtk.vtkCamera()
    camera.ParallelProjectionOn()
    camera.SetFocalPoint(*centre)
    camera.SetPosition(centre[0], centre[1] - 4 * radius, centre[2])
    camera.SetViewUp(0, 0, 1)
    camera.SetParallelScale(radius)  # half the image height in mm: fieldHeight / 2
    camera.SetClippingRange(radius, 7 * radius)
    return camera


class VtkRenderer:
    def __init__(self, mha, tf, shading, threads, step, size):
        reader = vtk.vtkMetaImageReader()
        reader.SetFileName(mha)
        reader.Update()
        self.image = reader.GetOutput()
        opacity = vtk.vtkPiecewiseFunction()
        for value, alpha in tf["opacity"]:
            opacity.AddPoint(value, alpha)
        color = vtk.vtkColorTransferFunction()
        for value, r, g, b in tf["color"]:
            color.AddRGBPoint(value, r, g, b)
        prop = vtk.vtkVolumeProperty()
        prop.SetScalarOpacity(opacity)
        prop.SetColor(color)
        prop.SetScalarOpacityUnitDistance(1.0)
        prop.SetInterpolationTypeToLinear()
        if shading:  # tfad's headlight: 0.3 ambient, 0.7 diffuse, 0.2 specular of power 40
            prop.ShadeOn()
            prop.SetAmbient(0.3)
            prop.SetDiffuse(0.7)
            prop.SetSpecular(0.2)
            prop.SetSpecularPower(40)
        mapper = vtk.vtkFixedPointVolumeRayCastMapper()
        mapper.SetInputConnection(reader.GetOutputPort())
        mapper.SetNumberOfThreads(threads)
        mapper.AutoAdjustSampleDistancesOff()
        mapper.LockSampleDistanceToInputSpacingOff()
        mapper.SetSampleDistance(step)
        mapper.SetImageSampleDistance(1.0)
        volume = vtk.vtkVolume()
        volume.SetMapper(mapper)
        volume.SetProperty(prop)
        self.renderer = vtk.vtkRenderer()
        self.renderer.AddVolume(volume)
        self.renderer.SetActiveCamera(orbit_camera(self.image))
        self.renderer.SetBackground(0, 0, 0)
        self.window = vtk.vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetSize(size, size)
        self.window.AddRenderer(self.renderer)
        self.window.Render()  # builds the mapper's structures: not part of a frame
        self.turn = 1e-3

    def frame_ms(self):
        # A camera change too small to see, so that the mapper casts every ray again.
        self.renderer.GetActiveCamera().Azimuth(self.turn)
        self.turn = -self.turn
        start = time.perf_counter()
        self.window.Render()
        return 1000 * (time.perf_counter() - start)

    def save_png(self, path):
        grab = vtk.vtkWindowToImageFilter()
        grab.SetInput(self.window)
        grab.Update()
        writer = vtk.vtkPNGWriter()
        writer.SetFileName(path)
        writer.SetInputConnection(grab.GetOutputPort())
        writer.Write()


def tfad_frame_ms(tfad, sidecar, tf_path, extra, threads, step, out_exr):
    # --force: every round writes the same image (tfad refuses to replace a file otherwise).
    output = run([tfad, "render", sidecar, "--tf", tf_path, "--threads", str(threads), "--step", str(step),
                  "-o", out_exr, "--force"] + extra)
    match = re.search(r"rendered \d+x\d+ in ([0-9.]+) ms", output)
    resident = re.search(r"resident\s+(\d+) bytes", output)
    return float(match.group(1)), int(resident.group(1)) if resident else None


def prepare(args, name):
    """The case's .tfad, its lossless voxels as MetaImage, and its TF file, in the work folder."""
    folder = os.path.join(args.work, name)
    os.makedirs(folder, exist_ok=True)
    sidecar, mha, tf_path = (os.path.join(folder, f) for f in ("volume.tfad", "volume.mha", "tf.json"))
    if name == "abdomen":
        tf_path = os.path.join(args.source, "ExampleData/TransferFunctions/abdomen.json")
        if not os.path.exists(sidecar):
            series = os.path.join(folder, "dicom")
            if not os.path.exists(series):
                run([args.tfad, "phantom", "abdomen", "-o", series])
            run([args.tfad, "compress", series, "-o", sidecar])
    else:
        with open(tf_path, "w") as f:
            json.dump(SKULL_TF, f)
        if not os.path.exists(sidecar):
            run([args.tfad, "compress", os.path.join(args.data, "dcm_qa_ct", name), "-o", sidecar])
    if not os.path.exists(mha):
        run([args.tfad, "decompress", sidecar, "-o", mha])
    with open(tf_path) as f:
        tf = json.load(f)
    return sidecar, mha, tf_path, tf


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--tfad", required=True, help="the tfad executable")
    parser.add_argument("--source", default=os.path.normpath(os.path.join(here, "../..")))
    parser.add_argument("--data", default=os.path.normpath(os.path.join(here, "../../../shared/data")))
    parser.add_argument("--work", default="out/vtk-comparison")
    parser.add_argument("--cases", default="philips-s2010,abdomen")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--step", type=float, default=0.5)
    parser.add_argument("--size", type=int, default=512)
    args = parser.parse_args()
    contenders = {
        "TFAD full": ["--scheme", "full", "--interpolation", "expand"],
        "TFAD full interblock": ["--scheme", "full", "--interpolation", "interblock"],
        "TFAD Fast 15:1": ["--scheme", "fast", "--ratio", "15", "--interpolation", "interblock"],
    }
    print(f"vtk_comparison: {args.size}x{args.size}, step {args.step} mm, {args.threads} threads, "
          f"{args.rounds} alternating rounds; VTK {vtk.vtkVersion.GetVTKVersion()}")
    for name in args.cases.split(","):
        sidecar, mha, tf_path, tf = prepare(args, name)
        for shading in (False, True):
            shade = ["--shading", "on" if shading else "off"]
            vtk_renderer = VtkRenderer(mha, tf, shading, args.threads, args.step, args.size)
            tag = f"{name}-{'shaded' if shading else 'unshaded'}"
            vtk_renderer.save_png(os.path.join(args.work, name, f"vtk-{tag}.png"))
            times = {"VTK": []}
            times.update({c: [] for c in contenders})
            resident = {}
            before = load_average()
            for _ in range(args.rounds):
                times["VTK"].append(vtk_renderer.frame_ms())
                for contender, extra in contenders.items():
                    exr = os.path.join(args.work, name, f"{contender.replace(' ', '-').replace(':', '')}-{tag}.exr")
                    ms, resident[contender] = tfad_frame_ms(args.tfad, sidecar, tf_path, extra + shade, args.threads,
                                                            args.step, exr)
                    times[contender].append(ms)
            after = load_average()
            vtk_median = statistics.median(times["VTK"])
            print(f"\n{tag} (load average before {before}, after {after})")
            for contender, values in times.items():
                median = statistics.median(values)
                memory = f", resident {resident[contender] / 1e6:.1f} MB" if resident.get(contender) else ""
                print(f"  {contender:22s} median {median:8.1f} ms (min {min(values):.1f}, max {max(values):.1f})"
                      f"  {median / vtk_median:5.2f}x VTK{memory}")


if __name__ == "__main__":
    main()
