#!/usr/bin/env python3
"""All of a report's figures in one interpreter: `tacsim report` calls this once instead of one
python per figure (matplotlib's import is most of a figure's time). Each --figure names a script
of this folder and its own command line, as it would take it alone:

usage: plot_report.py [-j N] [--progress]
                      --figure plot_fig6_track_errors.py fig6_segments.csv fig6.png
                      [--figure plot_fig9_yaw.py fig9_yaw.csv fig9.png --title T ...]...
       plot_report.py [-j N] [--progress] [--ready-fd FD] --stdin

--stdin reads the figures from standard input instead, one a line, each a JSON array of strings
(["plot_run.py", DATA, OUT, "--title", T]), and draws each as soon as it arrives, until the end of
the input: `tacsim report` starts it before its tables and calibrations, so the runs' figures are
drawn while it computes them. --ready-fd FD: "ready" is written to that inherited file
descriptor once matplotlib is imported, so the caller can tell a python that never ran this
script from figures that failed.

Each figure is drawn by its module's main(argv); -j N draws them in N processes forked from this
one after matplotlib's import (0: one per core; 1: in this process). The report pages
(report_html.py) run last, in this process, since they list the figures drawn. --progress prints
`[done/total]` lines on stderr (redrawn in place on a terminal). A figure that fails (an
exception or a non-zero return) is named on stderr and the others are still drawn; exit status 1
when any failed, 2 on a wrong command line, 3 when matplotlib or numpy cannot be imported.
With TACSIM_PLOT_TIMES set in the environment each figure's wall and CPU seconds go to stderr.
On SIGINT it exits with status 130 at once.
"""
import importlib
import json
import multiprocessing
import os
import signal
import sys
import time
import traceback

if __name__ == "__main__":
    # a Ctrl-C in the terminal reaches this interpreter as well as tacsim (one process group),
    # and tacsim reports the interruption: leave at once, with no traceback
    signal.signal(signal.SIGINT, lambda signum, frame: os._exit(128 + signum))

try:
    import plot_common  # noqa: F401  (matplotlib and its backend, once)
except ImportError as e:  # `tacsim report` says "plots skipped" with the packages to install
    sys.stderr.write(f"plot_report.py: cannot import matplotlib and numpy: {e}\n")
    sys.exit(3)

PAGES = "report_html.py"  # drawn after every figure


def split_figures(argv):
    """(jobs, progress, [[script, args...], ...] or None for --stdin) from the command line;
    None when malformed."""
    jobs, progress, figures, stdin = 1, False, [], False
    i = 0
    while i < len(argv) and not figures:
        if argv[i] == "-j" and i + 1 < len(argv) and argv[i + 1].isdigit():
            jobs, i = int(argv[i + 1]), i + 2
        elif argv[i] == "--progress":
            progress, i = True, i + 1
        elif argv[i] == "--stdin":
            stdin, i = True, i + 1
        elif argv[i] == "--ready-fd" and i + 1 < len(argv) and argv[i + 1].isdigit():
            say_ready(int(argv[i + 1]))
            i += 2
        elif argv[i] == "--figure":
            break
        else:
            return None
    jobs = jobs or os.cpu_count() or 1
    if stdin:
        return (jobs, progress, None) if i == len(argv) else None
    for arg in argv[i:]:
        if arg == "--figure":
            figures.append([])
        elif not figures:
            return None
        else:
            figures[-1].append(arg)
    if not valid(figures):
        return None
    return jobs, progress, figures


def say_ready(fd):
    try:
        with os.fdopen(fd, "w") as ready:
            ready.write("ready\n")
    except OSError:
        pass  # the caller stopped listening; it still sees the exit status


def valid(figures):
    return bool(figures) and all(f and f[0].endswith(".py") for f in figures)


def read_figures(stream):
    """The figures of --stdin, a JSON array a line, as they arrive; a line that is not an
    array of strings naming a script is named on stderr and skipped (it counts as failed)."""
    for number, line in enumerate(stream, 1):
        if not line.strip():
            continue
        try:
            figure = json.loads(line)
        except ValueError:
            figure = None
        if not (isinstance(figure, list) and all(isinstance(a, str) for a in figure)
                and valid([figure])):
            sys.stderr.write(f"plot_report.py: stdin line {number}: not a figure: {line!r}\n")
            yield None
            continue
        yield figure


def label(figure):
    """What a progress line names: the script, with its --title (a run's name) when it has one."""
    script, *args = figure
    title = args[args.index("--title") + 1] if "--title" in args[:-1] else ""
    return f"{os.path.basename(script)} {title}".strip()


def draw(figure):
    """Runs one figure's main(args); returns (label, status, wall seconds, CPU seconds)."""
    script, *args = figure
    name = os.path.splitext(os.path.basename(script))[0]
    start, start_cpu = time.monotonic(), time.process_time()
    try:
        status = importlib.import_module(name).main(args)
    except SystemExit as e:  # argparse on a bad command line
        status = e.code if isinstance(e.code, int) else 1
    except Exception:  # noqa: BLE001  (one figure's failure must not stop the others)
        traceback.print_exc()
        status = 1
    sys.stderr.flush()
    return (label(figure), status or 0, time.monotonic() - start,
            time.process_time() - start_cpu)


class Progress:
    """`[done/total] what` on stderr: redrawn in place on a terminal, one line each otherwise.
    `total` None (--stdin): the total is what has arrived so far."""

    def __init__(self, total, enabled):
        self.growing = total is None
        self.total, self.done, self.enabled = total or 0, 0, enabled
        self.tty = enabled and sys.stderr.isatty()
        self.start = time.monotonic()

    def arrived(self, count=1):
        if self.growing:
            self.total += count

    def step(self, what):
        self.done += 1
        if not self.enabled:
            return
        line = (f"report: [{self.done}/{self.total}] figures and pages drawn "
                f"({time.monotonic() - self.start:.1f} s, last: {what})")
        sys.stderr.write(("\r\033[K" + line) if self.tty else line + "\n")
        sys.stderr.flush()

    def finish(self):
        if self.tty and self.done:
            sys.stderr.write("\n")


def run_all(figures, jobs, progress):
    """Draws every figure of the iterable `figures` (in `jobs` processes) as it comes, the pages
    after all others; returns [(label, status, s)]. A None figure is a malformed one."""
    pages, results = [], []

    def plots():
        for figure in figures:
            if figure is None:
                progress.arrived()
                results.append(("a malformed figure line", 2, 0.0, 0.0))
                progress.step(results[-1][0])
            elif os.path.basename(figure[0]) == PAGES:
                pages.append(figure)
            else:
                progress.arrived()
                yield figure

    if jobs > 1:
        with multiprocessing.get_context("fork").Pool(jobs) as pool:
            # the pool's feeder thread reads `figures` (stdin too) while the workers draw
            for result in pool.imap_unordered(draw, plots()):
                results.append(result)
                progress.step(result[0])
    else:
        for figure in plots():
            results.append(draw(figure))
            progress.step(results[-1][0])
    progress.arrived(len(pages))
    for figure in pages:
        results.append(draw(figure))
        progress.step(results[-1][0])
    progress.finish()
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
    if figures is None:  # --stdin: how many is known at the end
        progress = Progress(None, show_progress)
        figures = read_figures(sys.stdin)
    else:
        progress = Progress(len(figures), show_progress and len(figures) > 1)
    failed = 0
    for what, status, seconds, cpu_seconds in run_all(figures, jobs, progress):
        if status:
            failed += 1
            sys.stderr.write(f"plot_report.py: {what} failed (status {status})\n")
        elif os.environ.get("TACSIM_PLOT_TIMES"):
            sys.stderr.write(f"plot_report.py: {what} {seconds:.2f} s ({cpu_seconds:.2f} s CPU)\n")
    return 1 if failed else 0


if __name__ == "__main__":
    status = main(sys.argv[1:])
    # every figure and page is written and closed: the interpreter's teardown of matplotlib's
    # objects (0.15 s after a campaign's report, which waits for this process) is skipped
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(status)
