#!/usr/bin/env python3
"""All of a report's figures in one interpreter: `tacsim report` calls this once instead of one
python per figure (matplotlib's import is most of a figure's time). Each --figure names a plot
script of this folder and its own command line, as it would take it alone:

usage: plot_report.py --figure plot_fig6_track_errors.py fig6_segments.csv fig6.png
                      [--figure plot_fig9_yaw.py fig9_yaw.csv fig9.png --title T ...]...

Each figure is drawn by its module's main(argv); one that fails (an exception or a non-zero
return) is named on stderr and the others are still drawn; exit status 1 when any failed,
2 on a wrong command line.
"""
import importlib
import os
import sys
import time
import traceback

import plot_common  # noqa: F401  (matplotlib and its backend, once)


def split_figures(argv):
    """[[script, args...], ...] from --figure SCRIPT ARGS... groups; None when malformed."""
    figures = []
    for arg in argv:
        if arg == "--figure":
            figures.append([])
        elif not figures:
            return None
        else:
            figures[-1].append(arg)
    if not figures or any(not f or not f[0].endswith(".py") for f in figures):
        return None
    return figures


def main(argv):
    figures = split_figures(argv)
    if figures is None:
        sys.stderr.write(__doc__)
        return 2
    here = os.path.dirname(os.path.abspath(__file__))
    if here not in sys.path:
        sys.path.insert(0, here)
    failed = []
    for script, *args in figures:
        name = os.path.splitext(os.path.basename(script))[0]
        start = time.monotonic()
        try:
            status = importlib.import_module(name).main(args)
        except SystemExit as e:  # argparse on a bad command line
            status = e.code if isinstance(e.code, int) else 1
        except Exception:  # noqa: BLE001  (one figure's failure must not stop the others)
            traceback.print_exc()
            status = 1
        if status:
            failed.append(script)
            sys.stderr.write(f"plot_report.py: {script} failed (status {status})\n")
        elif os.environ.get("TACSIM_PLOT_TIMES"):
            sys.stderr.write(f"plot_report.py: {script} {time.monotonic() - start:.2f} s\n")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
