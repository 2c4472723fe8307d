#!/usr/bin/env python3
"""All of a report's figures in one interpreter: `tacsim report` calls this once instead of one
python per figure (matplotlib's import is most of a figure's time). Each --figure names a script
of this folder and its own command line, as it would take it alone:

usage: plot_report.py [-j N] [--progress]
                      --figure plot_fig6_track_errors.py fig6_segments.csv fig6.png
                      [--figure plot_fig9_yaw.py fig9_yaw.csv fig9.png --title T ...]...

Each figure is drawn by its module's main(argv); -j N draws them in N processes forked from this
one after matplotlib's import (0: one per core; 1: in this process). The report pages
(report_html.py) run last, in this process, since they list the figures drawn. --progress prints
`[done/total]` lines on stderr (redrawn in place on a terminal). A figure that fails (an
exception or a non-zero return) is named on stderr and the others are still drawn; exit status 1
when any failed, 2 on a wrong command line.
"""
import importlib
import multiprocessing
import os
import sys
import time
import traceback

import plot_common  # noqa: F401  (matplotlib and its backend, once)

PAGES = "report_html.py"  # drawn after every figure


def split_figures(argv):
    """(jobs, progress, [[script, args...], ...]) from the command line; None when malformed."""
    jobs, progress, figures = 1, False, []
    i = 0
    while i < len(argv) and not figures:
        if argv[i] == "-j" and i + 1 < len(argv) and argv[i + 1].isdigit():
            jobs, i = int(argv[i + 1]), i + 2
        elif argv[i] == "--progress":
            progress, i = True, i + 1
        elif argv[i] == "--figure":
            break
        else:
            return None
    for arg in argv[i:]:
        if arg == "--figure":
            figures.append([])
        elif not figures:
            return None
        else:
            figures[-1].append(arg)
    if not figures or any(not f or not f[0].endswith(".py") for f in figures):
        return None
    return jobs or os.cpu_count() or 1, progress, figures


def label(figure):
    """What a progress line names: the script, with its --title (a run's name) when it has one."""
    script, *args = figure
    title = args[args.index("--title") + 1] if "--title" in args[:-1] else ""
    return f"{os.path.basename(script)} {title}".strip()


def draw(figure):
    """Runs one figure's main(args); returns (label, status, seconds)."""
    script, *args = figure
    name = os.path.splitext(os.path.basename(script))[0]
    start = time.monotonic()
    try:
        status = importlib.import_module(name).main(args)
    except SystemExit as e:  # argparse on a bad command line
        status = e.code if isinstance(e.code, int) else 1
    except Exception:  # noqa: BLE001  (one figure's failure must not stop the others)
        traceback.print_exc()
        status = 1
    sys.stderr.flush()
    return label(figure), status or 0, time.monotonic() - start


class Progress:
    """`[done/total] what` on stderr: redrawn in place on a terminal, one line each otherwise."""

    def __init__(self, total, enabled):
        self.total, self.done, self.enabled = total, 0, enabled
        self.tty = enabled and sys.stderr.isatty()
        self.start = time.monotonic()

    def step(self, what):
        self.done += 1
        if not self.enabled:
            return
        line = (f"report: [{self.done}/{self.total}] figures and pages drawn "
                f"({time.monotonic() - self.start:.1f} s, last: {what})")
        sys.stderr.write(("\r\033[K" + line) if self.tty else line + "\n")
        if self.tty and self.done == self.total:
            sys.stderr.write("\n")
        sys.stderr.flush()


def run_all(figures, jobs, progress):
    """Draws every figure (in `jobs` processes), then the pages; returns [(label, status, s)]."""
    plots = [f for f in figures if os.path.basename(f[0]) != PAGES]
    pages = [f for f in figures if os.path.basename(f[0]) == PAGES]
    results = []
    jobs = min(jobs, len(plots))
    if jobs > 1:
        with multiprocessing.get_context("fork").Pool(jobs) as pool:
            for result in pool.imap_unordered(draw, plots):
                results.append(result)
                progress.step(result[0])
    else:
        for figure in plots:
            results.append(draw(figure))
            progress.step(results[-1][0])
    for figure in pages:
        results.append(draw(figure))
        progress.step(results[-1][0])
    return results


def main(argv):
    parsed = split_figures(argv)
    if parsed is None:
        sys.stderr.write(__doc__)
        return 2
    jobs, show_progress, figures = parsed
    here = os.path.dirname(os.path.abspath(__file__))
    if here not in sys.path:
        sys.path.insert(0, here)
    progress = Progress(len(figures), show_progress and len(figures) > 1)
    failed = 0
    for what, status, seconds in run_all(figures, jobs, progress):
        if status:
            failed += 1
            sys.stderr.write(f"plot_report.py: {what} failed (status {status})\n")
        elif os.environ.get("TACSIM_PLOT_TIMES"):
            sys.stderr.write(f"plot_report.py: {what} {seconds:.2f} s\n")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
