#!/usr/bin/env python3
"""Every tacsim command in the README works as written.

Runs each `build/src/app/tacsim ...` line of the README's ```sh blocks, in order, in a scratch
folder where `build` and `scenarios` point at the real ones, and fails naming the command and
its exit status when one does not exit 0. `scripts/run` and `scripts/test` are the main job and
this test suite themselves and are not run here.
Usage: check_readme_tour.py REPO_ROOT BUILD_DIR SCRATCH_DIR
"""
import os
import pathlib
import shlex
import shutil
import subprocess
import sys


def readme_commands(readme):
    commands, in_sh = [], False
    for line in readme.read_text().splitlines():
        if line.startswith("```"):
            in_sh = line.strip() == "```sh" and not in_sh
            continue
        if in_sh and line.startswith("build/src/app/tacsim "):
            commands.append(line.split("  #", 1)[0].strip())
    return commands


def main():
    root, build, scratch = (pathlib.Path(a).resolve() for a in sys.argv[1:4])
    shutil.rmtree(scratch, ignore_errors=True)
    scratch.mkdir(parents=True)
    os.symlink(build, scratch / "build")
    os.symlink(root / "scenarios", scratch / "scenarios")
    commands = readme_commands(root / "README.md")
    if len(commands) < 5:
        print(f"README tour: only {len(commands)} tacsim commands found in README.md")
        return 1
    failed = 0
    for command in commands:
        result = subprocess.run(shlex.split(command), cwd=scratch, capture_output=True, text=True)
        status = "ok" if result.returncode == 0 else f"FAILED (exit {result.returncode})"
        print(f"{status}: {command}")
        if result.returncode != 0:
            failed += 1
            print(result.stdout[-2000:] + result.stderr[-2000:])
    print(f"README tour: {len(commands) - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
