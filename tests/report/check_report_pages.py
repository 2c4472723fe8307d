#!/usr/bin/env python3
"""The report pages in a real browser (integration label). Flies a small batch (two short runs:
tests/batch/data/tiny_a.yaml and scenarios/faults/encoder_read_failure.yaml, one trial each) and a
2-point sweep (tests/sweep/data/tiny_sweep.yaml), writes their pages with `tacsim report` (the
batch, one run alone with --out) and `tacsim sweep`, and opens every page - the batch's, each
run's page it links, the lone run's and the sweep's - in Debian's headless chromium through
chromium-driver and python3-selenium. Each page must

  - load without a console message of level WARNING or SEVERE (a missing image or file is one),
  - fetch nothing from the network and run no script (no http(s) URL, no <script>, no external
    style sheet),
  - resolve every image (loaded, with a width), video and link to an existing file,
  - show in its tables the numbers of summary.json, metrics.json or sweep.csv: every cell that
    names its source (data-key) holds the source's exact value and shows it rounded, and, read
    by column header, Table II, the mission outcomes and the sweep table equal their sources.

One run folder holds a placeholder .mp4, so its page must link the video. Exit status 77 (ctest
SKIP_RETURN_CODE), with the reason, where chromium, its driver or selenium is not installed or
the browser does not start.

usage: check_report_pages.py TACSIM REPO_ROOT OUT_DIR
"""
import csv
import json
import os
import shutil
import subprocess
import sys
import urllib.parse
import urllib.request

SKIP = 77
TACSIM, ROOT, OUT = sys.argv[1], os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3])
problems = []


def skip(reason):
    print(f"SKIP: {reason}")
    sys.exit(SKIP)


def browser():
    """A headless chromium driven by selenium, or skip with the reason."""
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    driver = shutil.which("chromedriver") or (
        "/usr/bin/chromedriver" if os.path.exists("/usr/bin/chromedriver") else None)
    if not chromium or not driver:
        skip("chromium or chromedriver is not installed (apt-get install chromium "
             "chromium-driver python3-selenium; scripts/setup does)")
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.options import Options
        from selenium.webdriver.chrome.service import Service
    except ImportError:
        skip("python3-selenium is not installed (apt-get install python3-selenium)")
    options = Options()
    options.binary_location = chromium
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                "--allow-file-access-from-files"):
        options.add_argument(arg)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    try:
        return webdriver.Chrome(service=Service(driver), options=options)
    except Exception as e:  # noqa: BLE001  (any failure to start is a reason to skip)
        skip(f"chromium does not start headless: {str(e).splitlines()[0]}")


def tacsim(*args, ok=(0,)):
    done = subprocess.run([TACSIM, *args], capture_output=True, text=True)
    if done.returncode not in ok:
        sys.exit(f"FAIL: tacsim {' '.join(args)} exited {done.returncode}\n{done.stdout}"
                 f"{done.stderr}")
    return done


def make_folders():
    shutil.rmtree(OUT, ignore_errors=True)
    batch, sweep = os.path.join(OUT, "batch"), os.path.join(OUT, "sweep")
    tacsim("batch", os.path.join(ROOT, "tests/batch/data/tiny_a.yaml"),
           os.path.join(ROOT, "scenarios/faults/encoder_read_failure.yaml"), "--trials", "1",
           "-j", "2", "--out", batch, "--quiet")
    runs = sorted(d for d in os.listdir(batch) if os.path.exists(os.path.join(batch, d, "metrics.json")))
    with open(os.path.join(batch, runs[0], "flight.mp4"), "wb") as f:
        f.write(b"\0" * 64)  # a placeholder: the page must link a video the folder holds
    report = tacsim("report", batch)
    if "figures and pages drawn" not in report.stderr:
        problems.append(f"tacsim report printed no progress: {report.stderr}")
    tacsim("report", os.path.join(batch, runs[1]), "--out", os.path.join(OUT, "single"))
    tacsim("sweep", os.path.join(ROOT, "tests/sweep/data/tiny_sweep.yaml"), "-j", "2", "--out",
           sweep, "--quiet")
    return batch, runs, sweep


def local_path(url):
    parsed = urllib.parse.urlparse(url)
    return urllib.request.url2pathname(parsed.path) if parsed.scheme == "file" else None


def check_resources(driver, page):
    """Console, network, images and links of the loaded page; returns the linked pages."""
    for entry in driver.get_log("browser"):
        if entry["level"] in ("WARNING", "SEVERE"):
            problems.append(f"{page}: console {entry['level']}: {entry['message']}")
    if driver.execute_script("return document.scripts.length"):
        problems.append(f"{page}: holds a <script>")
    images = driver.execute_script(
        "return Array.from(document.images).map(i => [i.src, i.complete, i.naturalWidth])")
    for src, complete, width in images:
        if not complete or width == 0:
            problems.append(f"{page}: image {src} did not load")
    urls = driver.execute_script(
        "return Array.from(document.querySelectorAll('[href],[src]'))"
        ".map(e => e.href || e.src)")
    linked = []
    for url in urls + [src for src, _, _ in images]:
        path = local_path(url.split("#", 1)[0])
        if path is None:
            problems.append(f"{page}: {url} is not a local file (the page must open offline)")
        elif not os.path.isfile(path):
            problems.append(f"{page}: link {url} does not resolve to a file")
        elif path.endswith("report.html") and path != page:
            linked.append(path)
    return linked, len(images), urls


def source_value(page, key, cache):
    """The value a data-key names: FILE#a/b/c in a JSON file (a trailing /length: a list's
    length) or FILE#row/column of a CSV, FILE relative to the page."""
    name, _, path = key.partition("#")
    file = os.path.normpath(os.path.join(os.path.dirname(page), name))
    if file not in cache:
        with open(file, newline="") as f:
            cache[file] = list(csv.DictReader(f)) if file.endswith(".csv") else json.load(f)
    data = cache[file]
    if file.endswith(".csv"):
        row, _, column = path.partition("/")
        return data[int(row)][column]
    for part in path.split("/"):
        if part == "length" and isinstance(data, list):
            return len(data)
        data = data[int(part)] if isinstance(data, list) else data[part]
    return data


def shows(text, value):
    """The cell text is `value` rounded to the text's decimals."""
    decimals = len(text.split(".", 1)[1]) if "." in text else 0
    return abs(float(text) - float(value)) <= 0.5 * 10 ** -decimals + 1e-9


def check_keyed_cells(driver, page):
    cells = driver.execute_script(
        "return Array.from(document.querySelectorAll('td[data-key]'))"
        ".map(c => [c.dataset.key, c.dataset.value, c.textContent])")
    cache = {}
    for key, value, text in cells:
        try:
            expected = source_value(page, key, cache)
        except (KeyError, IndexError, ValueError, OSError) as e:
            problems.append(f"{page}: cell {key}: no such value in its source ({e!r})")
            continue
        if float(value) != float(expected) or not shows(text, expected):
            problems.append(f"{page}: cell {key} shows {text} ({value}), the source has {expected}")
    return len(cells)


def table_rows(driver, cls):
    """[{header: text}] of the page's table of class `cls`."""
    return driver.execute_script(
        "const t = document.querySelector('table.' + arguments[0]); if (!t) return [];"
        "const h = Array.from(t.querySelectorAll('thead th')).map(c => c.textContent);"
        "return Array.from(t.querySelectorAll('tbody tr')).map(r => Object.fromEntries("
        "Array.from(r.cells).map((c, i) => [h[i], c.textContent])));", cls)


def expect(page, what, text, value):
    if value is None and text == "-":
        return
    if value is None or text == "-" or not shows(text, value):
        problems.append(f"{page}: {what} shows {text}, the source has {value}")


def check_summary_tables(driver, page, summary):
    """Table II and the mission outcomes, read by header, against summary.json."""
    groups = {g["name"]: g for g in summary["scenarios"] + [summary["total"]]}
    table2 = table_rows(driver, "table2")
    if len(table2) != len(groups):
        problems.append(f"{page}: Table II has {len(table2)} rows, summary.json {len(groups)}")
    columns = {"N": ("n",), "yaw mean [deg]": ("yaw_error_deg", "mean"),
               "min": ("yaw_error_deg", "min"), "max": ("yaw_error_deg", "max"),
               "std": ("yaw_error_deg", "std"), "coverage [%]": ("coverage_pct_mean",)}
    for row in table2:
        group = groups[row["scenario"]]
        for header, path in columns.items():
            value = group
            for part in path:
                value = value.get(part) if isinstance(value, dict) else None
            expect(page, f"Table II {row['scenario']} {header}", row[header], value)
    for row in table_rows(driver, "outcomes"):
        group = groups[row["scenario"]]
        expect(page, f"outcomes {row['scenario']} runs", row["runs"], group["runs"])
        expect(page, f"outcomes {row['scenario']} completed", row["completed"], group["completed"])
        for name, count in group["mission_outcomes"].items():
            if name != "completed":
                expect(page, f"outcomes {row['scenario']} {name}", row.get(name, "-"), count)


def check_sweep_table(driver, page, sweep_csv):
    with open(sweep_csv, newline="") as f:
        points = {p["point"]: p for p in csv.DictReader(f)}
    rows = table_rows(driver, "sweep")
    if len(rows) != len(points):
        problems.append(f"{page}: the sweep table has {len(rows)} rows, sweep.csv {len(points)}")
    for row in rows:
        point = points[row["point"]]
        for header, text in row.items():
            if header in point and header not in ("point", "failure") and point[header] != "":
                try:
                    expect(page, f"point {row['point']} {header}", text, float(point[header]))
                except ValueError:  # an axis value written as text
                    if text != point[header]:
                        problems.append(f"{page}: point {row['point']} {header}: {text}")


def visit(driver, page, checked):
    driver.get("file://" + urllib.request.pathname2url(page))
    linked, images, urls = check_resources(driver, page)
    cells = check_keyed_cells(driver, page)
    checked[page] = (images, cells, urls)
    return linked


def main():
    driver = browser()
    try:
        batch, runs, sweep = make_folders()
        checked = {}
        pages = [os.path.join(batch, "report.html")]
        while pages:
            page = pages.pop()
            if page not in checked:
                pages += visit(driver, page, checked)
        with open(os.path.join(batch, "summary.json")) as f:
            check_summary_tables(driver_at(driver, os.path.join(batch, "report.html")),
                                 os.path.join(batch, "report.html"), json.load(f))
        for run in runs:
            if os.path.join(batch, run, "report.html") not in checked:
                problems.append(f"the batch page does not link {run}/report.html")
        video_page = os.path.join(batch, runs[0], "report.html")
        if not any(u.endswith("flight.mp4") for u in checked.get(video_page, (0, 0, []))[2]):
            problems.append(f"{video_page}: the run's video is not linked")
        for page in (os.path.join(OUT, "single", "report.html"), os.path.join(sweep, "report.html")):
            visit(driver, page, checked)
        check_sweep_table(driver, os.path.join(sweep, "report.html"),
                          os.path.join(sweep, "sweep.csv"))
    finally:
        driver.quit()
    # the figures each page must show: the report's six (Figs. 6-10 and the feedback paths),
    # a run's two, the lone run's both, the sweep's map
    least = {os.path.join(batch, "report.html"): 6, os.path.join(OUT, "single", "report.html"): 8,
             os.path.join(sweep, "report.html"): 1}
    for page, (images, _, _) in checked.items():
        if images < least.get(page, 2):
            problems.append(f"{page}: {images} images, expected at least {least.get(page, 2)}")
    for page, (images, cells, _) in sorted(checked.items()):
        print(f"{os.path.relpath(page, OUT)}: {images} images, {cells} numbers checked")
    for problem in problems:
        print(f"FAIL: {problem}")
    return 1 if problems else 0


def driver_at(driver, page):
    driver.get("file://" + urllib.request.pathname2url(page))
    return driver


if __name__ == "__main__":
    sys.exit(main())
