#!/usr/bin/env python3
"""Checks TFAD's layering: the modules depend one way, along the data flow, and only the ITK
bridge includes ITK.

Each module declares itself in its folder's tfad-module.cmake (tfad_module_declaration: the
library's name, INTERNAL, DEPENDS, PRIVATE_DEPENDS, TEST_DEPENDS); the top-level CMakeLists.txt
adds the modules in the order of the data flow (tfad_add_module). The check fails when
- a module folder has no declaration, or one the top-level CMakeLists.txt does not add,
- a library is not named after its folder (tfad<Folder>),
- a module depends on one that is not a declared module, or (DEPENDS, PRIVATE_DEPENDS) on one
  that the data flow does not place before it,
- a module whose headers are installed depends publicly on an INTERNAL one (whose are not),
- a file includes a TFAD header of a module it does not depend on: a public header through
  DEPENDS (directly or through others), a source also through PRIVATE_DEPENDS, a test also
  through TEST_DEPENDS,
- a file that cannot reach the ITK bridge includes an ITK header.
`--self-test` runs the check on a small made-up tree with one breach of each kind.
"""
import os
import re
import sys
import tempfile

BRIDGE = "tfadITKBridge"
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]', re.M)
MODULE_ROOTS = ("Modules", "Applications")


def data_flow(root):
    """The module folders in the order the top-level CMakeLists.txt adds them."""
    text = open(os.path.join(root, "CMakeLists.txt")).read()
    return re.findall(r"^\s*tfad_add_module\(([\w/]+)\)", text, re.M)


def module_folders(root):
    """Every folder that holds a module: Modules/<Group>/<Module>, or Applications/<Name> with a
    library (an include/ folder)."""
    folders = []
    for top in MODULE_ROOTS:
        base = os.path.join(root, top)
        groups = [os.path.join(top, g) for g in sorted(os.listdir(base))] if os.path.isdir(base) else []
        candidates = [os.path.join(g, m) for g in groups for m in sorted(os.listdir(os.path.join(root, g)))] \
            if top == "Modules" else groups
        for folder in candidates:
            path = os.path.join(root, folder)
            if os.path.isdir(os.path.join(path, "include")) or os.path.isfile(os.path.join(path, "tfad-module.cmake")):
                folders.append(folder)
    return folders


def declaration(root, folder):
    """(name, internal, depends, private_depends, test_depends) from the folder's
    tfad-module.cmake, or None."""
    path = os.path.join(root, folder, "tfad-module.cmake")
    if not os.path.isfile(path):
        return None
    text = re.sub(r"#.*", "", open(path).read())
    text = re.sub(r'"[^"]*"', "", text)
    match = re.search(r"tfad_module_declaration\(\s*(\w+)(.*?)\)", text, re.S)
    if not match:
        return None
    words = match.group(2).split()
    lists, current = {"DEPENDS": [], "PRIVATE_DEPENDS": [], "TEST_DEPENDS": []}, None
    for word in words:
        if word in ("DEPENDS", "PRIVATE_DEPENDS", "TEST_DEPENDS", "DESCRIPTION"):
            current = word
        elif word == "INTERNAL":
            current = None
        elif current in lists:
            lists[current].append(word)
    return (match.group(1), "INTERNAL" in words, lists["DEPENDS"], lists["PRIVATE_DEPENDS"],
            lists["TEST_DEPENDS"])


def check(root):
    problems = []
    order = data_flow(root)
    rank = {folder: i for i, folder in enumerate(order)}
    modules = {}  # library -> (folder, internal, depends, private_depends, test_depends)
    for folder in module_folders(root):
        declared = declaration(root, folder)
        if declared is None:
            problems.append(f"{folder}: no tfad-module.cmake with a tfad_module_declaration")
            continue
        name = declared[0]
        if folder not in rank:
            problems.append(f"{folder}: not placed in the data flow (no tfad_add_module in CMakeLists.txt)")
        if name != "tfad" + os.path.basename(folder):
            problems.append(f"{folder}: the library {name} is not named after its folder (tfad{os.path.basename(folder)})")
        modules[name] = (folder,) + declared[1:]

    for name, (folder, internal, depends, private_depends, test_depends) in modules.items():
        for target in depends + private_depends + test_depends:
            if target not in modules:
                problems.append(f"{folder}: depends on {target}, which is not a declared module")
        for target in depends + private_depends:
            target_folder = modules.get(target, (None,))[0]
            if folder in rank and target_folder in rank and rank[target_folder] >= rank[folder]:
                problems.append(f"{folder} depends on {target_folder}, which comes after it in the data flow")
        for target in depends:
            if not internal and target in modules and modules[target][1]:
                problems.append(f"{folder}: its installed headers depend on {target}, which is INTERNAL "
                                "(make it a PRIVATE_DEPENDS)")

    def closure(starts):
        seen, stack = set(), list(starts)
        while stack:
            library = stack.pop()
            if library in modules and library not in seen:
                seen.add(library)
                stack.extend(modules[library][2])
        return seen

    owner = {}
    for name, (folder, *_) in modules.items():
        include = os.path.join(root, folder, "include")
        for header in os.listdir(include) if os.path.isdir(include) else ():
            owner[header] = name
    for name, (folder, internal, depends, private_depends, test_depends) in modules.items():
        public_reach = closure([name])
        source_reach = closure([name] + private_depends)
        test_reach = closure([name] + private_depends + test_depends)
        for directory, _, files in os.walk(os.path.join(root, folder)):
            for file_name in files:
                if not file_name.endswith((".h", ".cxx", ".hxx")):
                    continue
                file = os.path.join(directory, file_name)
                relative = os.path.relpath(file, root)
                part = os.path.relpath(directory, os.path.join(root, folder)).split(os.sep)[0]
                reachable = {"test": test_reach, "include": public_reach}.get(part, source_reach)
                for included in INCLUDE.findall(open(file, errors="replace").read()):
                    if included.startswith("itk") and BRIDGE not in reachable:
                        problems.append(f"{relative}: includes the ITK header {included} outside the ITK bridge")
                    target = owner.get(included)
                    if target and target not in reachable:
                        problems.append(f"{relative}: includes {included} of {modules[target][0]}, which {folder} does not depend on")
    return problems, len(modules)


def self_test():
    """A made-up tree with one breach of each kind: all must be found."""
    with tempfile.TemporaryDirectory() as root:
        def write(path, text):
            os.makedirs(os.path.dirname(os.path.join(root, path)), exist_ok=True)
            open(os.path.join(root, path), "w").write(text)

        def module(folder, declared, header, text=""):
            write(f"{folder}/tfad-module.cmake", f"tfad_module_declaration({declared})\n")
            write(f"{folder}/include/{header}", text)

        module("Modules/Core/Common", 'tfadCommon DESCRIPTION "the (base)"', "tfadCommon.h", "#include <itkImage.h>\n")
        module("Modules/Codec/Sidecar", "tfadSidecar DEPENDS tfadCommon TEST_DEPENDS tfadNowhere", "tfadSidecar.h",
               '#include "tfadCommon.h"\n#include "tfadLevelSelection.h"\n')
        module("Modules/LOD/LevelSelection", "tfadLevelSelection DEPENDS tfadCommon", "tfadLevelSelection.h")
        module("Modules/Core/Phantoms", "tfadPhantoms DEPENDS tfadSidecar", "tfadPhantoms.h")
        module("Modules/Metrics/Quality", "tfadMetrics", "tfadMetrics.h")
        module("Modules/Codec/Entropy", "tfadEntropy INTERNAL", "tfadEntropy.h")
        module("Modules/Codec/Wavelet", "tfadWavelet DEPENDS tfadEntropy PRIVATE_DEPENDS tfadCommon", "tfadWavelet.h",
               '#include "tfadCommon.h"\n')
        write("Modules/IO/Images/include/tfadImages.h", "\n")
        write("CMakeLists.txt", "".join(f"tfad_add_module(Modules/{m})\n" for m in
                                        ("Core/Common", "Core/Phantoms", "Codec/Entropy", "Codec/Wavelet",
                                         "Codec/Sidecar", "LOD/LevelSelection")))
        found, _ = check(root)
    expected = ["includes the ITK header itkImage.h", "includes tfadLevelSelection.h of Modules/LOD/LevelSelection",
                "Modules/Core/Phantoms depends on Modules/Codec/Sidecar", "Modules/Metrics/Quality: not placed",
                "the library tfadMetrics is not named after its folder", "depends on tfadNowhere, which is not a declared",
                "Modules/IO/Images: no tfad-module.cmake",
                "Modules/Codec/Wavelet: its installed headers depend on tfadEntropy, which is INTERNAL",
                "Modules/Codec/Wavelet/include/tfadWavelet.h: includes tfadCommon.h of Modules/Core/Common"]
    missing = [e for e in expected if not any(e in p for p in found)]
    for e in missing:
        print("self-test: not found:", e)
    unexpected = [p for p in found if not any(e in p for e in expected)]
    for p in unexpected:
        print("self-test: unexpected:", p)
    print(f"{len(expected) - len(missing)} passed, {len(missing) + len(unexpected)} failed")
    return 1 if missing or unexpected else 0


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    root = sys.argv[1] if len(sys.argv) > 1 else os.getcwd()
    problems, count = check(root)
    for problem in problems:
        print(problem)
    print(f"layering: {count} modules, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
