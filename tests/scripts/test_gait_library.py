#!/usr/bin/env python3
"""scripts/gait/library.py's variant(): the option's line goes right after its top-level section
key (not after a nested key of the same name), every `file:` is made absolute against the
library's folder, the rest of the text is kept line for line, and a scenario without the section
is refused naming the section (library.py then exits with code 2). Standard library only; exits 1 naming the first check
that fails.
"""
import importlib.util, os, sys

here = os.path.dirname(os.path.abspath(__file__))
spec = importlib.util.spec_from_file_location("library", os.path.join(here, "..", "..", "scripts", "gait", "library.py"))
library = importlib.util.module_from_spec(spec)
spec.loader.exec_module(library)


def check(ok, what):
    if not ok:
        print("FAILED:", what)
        sys.exit(1)


text = """controller:   # the controller
  horizon: 1.8
crowd:
  file: crowds/a.csv
  replay:
    file: ../../data/ucy/z.txt
  strategy:
strategy:
  name: relaxed-all
"""
out = library.variant(text, "/lib/scenarios/library", {"strategy:": "  adaptive_timing: {first_support: true}"})
check(out.splitlines() == [
    "controller:   # the controller",
    "  horizon: 1.8",
    "crowd:",
    "  file: /lib/scenarios/library/crowds/a.csv",
    "  replay:",
    "    file: /lib/data/ucy/z.txt",
    "  strategy:",
    "strategy:",
    "  adaptive_timing: {first_support: true}",
    "  name: relaxed-all",
], "the inserted line and the absolute files: " + repr(out))
out = library.variant(text, "/lib", {"controller:": "  turning: {yaw_reference: away_from_collision}"})
check(out.splitlines()[1] == "  turning: {yaw_reference: away_from_collision}", "after a key with a comment")
try:
    library.variant("robot:\n  gravity: 9.81\n", "/lib", {"strategy:": "  x: 1"})
    check(False, "a scenario without the section is refused")
except ValueError as e:
    check(str(e) == "expected a top-level strategy: section, got none", "the refusal names the section")
print("ok")
