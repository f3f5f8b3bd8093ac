#!/usr/bin/env python3
"""Checks TFAD's layering: the modules depend one way, along the data flow, and only the ITK
bridge and the DICOM reader include ITK.

Each module's dependencies are read from its CMakeLists.txt (the DEPENDS of tfad_module, or
the bridge's bridgeDepends). The check fails when
- a module depends on one that the top-level CMakeLists.txt does not add before it (the data flow),
- a source or header includes a TFAD header of a module it does not depend on (directly or
  through others),
- a file outside the bridge and the DICOM module includes an ITK header.
`--self-test` runs the check on a small made-up tree with one breach of each kind.
"""
import os
import re
import sys
import tempfile

ITK_MODULES = {"Bridge/ITK", "IO/DICOM"}
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]', re.M)


def ranks(root):
    """The modules in the order of the data flow, as the top-level CMakeLists.txt adds them: a
    module may depend only on modules added before it."""
    text = open(os.path.join(root, "CMakeLists.txt")).read()
    return re.findall(r"^\s*add_subdirectory\(Modules/(\w+/\w+)\)", text, re.M)


def module_dirs(root):
    modules = {}
    base = os.path.join(root, "Modules")
    for group in sorted(os.listdir(base)):
        for name in sorted(os.listdir(os.path.join(base, group))):
            path = os.path.join(base, group, name)
            if os.path.isfile(os.path.join(path, "CMakeLists.txt")):
                modules[group + "/" + name] = path
    return modules


def declared(modules):
    """Library name -> module, and module -> the tfad libraries its CMakeLists depends on."""
    library_of, depends = {}, {}
    for module, path in modules.items():
        text = open(os.path.join(path, "CMakeLists.txt")).read()
        libraries = re.findall(r"(?:tfad_module|add_library)\((tfad\w+)", text)
        for library in libraries:
            library_of[library] = module
        names = set()
        for block in re.findall(r"tfad_module\(\s*\w+(.*?)\)", text, re.S):
            match = re.search(r"\bDEPENDS(.*?)(?:PRIVATE_DEPENDS|$)", block, re.S)
            names.update(re.findall(r"\btfad\w+", match.group(1)) if match else ())
        for block in re.findall(r"set\(bridgeDepends(.*?)\)", text, re.S):
            names.update(re.findall(r"\btfad\w+", block))
        depends[module] = names
    return library_of, depends


def check(root):
    problems = []
    modules = module_dirs(root)
    library_of, depends = declared(modules)
    graph = {m: {library_of[n] for n in names if n in library_of and library_of[n] != m} for m, names in depends.items()}
    order = ranks(root)
    for module in modules:
        if module not in order:
            problems.append(f"{module}: not placed in the data flow (no add_subdirectory in CMakeLists.txt)")
    rank = {m: i for i, m in enumerate(order)}
    for module, targets in graph.items():
        for target in targets:
            if module in rank and target in rank and rank[target] >= rank[module]:
                problems.append(f"{module} depends on {target}, which comes after it in the data flow")

    def closure(module, seen=None):
        seen = set() if seen is None else seen
        for target in graph.get(module, ()):
            if target not in seen:
                seen.add(target)
                closure(target, seen)
        return seen

    owner = {}
    for module, path in modules.items():
        include = os.path.join(path, "include")
        for header in os.listdir(include) if os.path.isdir(include) else ():
            owner[header] = module
    for module, path in modules.items():
        reachable = closure(module) | {module}
        for folder, _, files in os.walk(path):
            for name in files:
                if not name.endswith((".h", ".cxx", ".hxx")):
                    continue
                file = os.path.join(folder, name)
                relative = os.path.relpath(file, root)
                is_test = os.sep + "test" + os.sep in file
                for included in INCLUDE.findall(open(file, errors="replace").read()):
                    if included.startswith("itk") and module not in ITK_MODULES and not is_test:
                        problems.append(f"{relative}: includes the ITK header {included} outside the ITK bridge")
                    target = owner.get(included)
                    if target and target not in reachable and not is_test:
                        problems.append(f"{relative}: includes {included} of {target}, which {module} does not depend on")
    return problems


def self_test():
    """A made-up tree with one breach of each kind: all four must be found."""
    with tempfile.TemporaryDirectory() as root:
        def write(path, text):
            os.makedirs(os.path.dirname(os.path.join(root, path)), exist_ok=True)
            open(os.path.join(root, path), "w").write(text)
        write("Modules/Core/Common/CMakeLists.txt", "tfad_module(tfadCore SOURCES a.cxx)\n")
        write("Modules/Core/Common/include/tfadCore.h", "#include <itkImage.h>\n")
        write("Modules/Codec/Sidecar/CMakeLists.txt", "tfad_module(tfadSidecar SOURCES b.cxx DEPENDS tfadCore)\n")
        write("Modules/Codec/Sidecar/include/tfadSidecar.h", '#include "tfadCore.h"\n#include "tfadLOD.h"\n')
        write("Modules/LOD/Selection/CMakeLists.txt", "tfad_module(tfadLOD SOURCES c.cxx DEPENDS tfadCore)\n")
        write("Modules/LOD/Selection/include/tfadLOD.h", "\n")
        write("Modules/Core/Phantoms/CMakeLists.txt", "tfad_module(tfadPhantoms SOURCES d.cxx DEPENDS tfadSidecar)\n")
        write("Modules/Metrics/Quality/CMakeLists.txt", "tfad_module(tfadMetrics SOURCES e.cxx)\n")
        write("CMakeLists.txt", "".join(f"add_subdirectory(Modules/{m})\n"
                                        for m in ("Core/Common", "Core/Phantoms", "Codec/Sidecar", "LOD/Selection")))
        found = check(root)
    expected = ["includes the ITK header itkImage.h", "includes tfadLOD.h of LOD/Selection",
                "Core/Phantoms depends on Codec/Sidecar", "Metrics/Quality: not placed in the data flow"]
    missing = [e for e in expected if not any(e in p for p in found)]
    for e in missing:
        print("self-test: not found:", e)
    print(f"{len(expected) - len(missing)} passed, {len(missing)} failed")
    return 1 if missing else 0


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    root = sys.argv[1] if len(sys.argv) > 1 else os.getcwd()
    problems = check(root)
    for problem in problems:
        print(problem)
    print(f"layering: {len(module_dirs(root))} modules, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
