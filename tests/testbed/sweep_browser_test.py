#!/usr/bin/env python3
"""sweep.html in headless Chromium (issue 16): `splintr-sim aggregate` on a hand-made finished
sweep (BIN_DIR/testbed_sweep_fixture: 2 configurations x 3 seeds x 2 methods, a threshold
grid) writes a page that loads with no console error and nothing external, draws one dot per
task and method in each distribution, one mean per configuration and method, one PR curve per
task and method, one legend entry per method, and each measure against the threshold with a
line per method. Uses report_browser_test's WebDriver client (stdlib only).

Usage: sweep_browser_test.py SOURCE_DIR BIN_DIR
"""

import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import report_browser_test as rb  # noqa: E402

check = rb.check


def check_sweep_page(wd, page):
    wd.s("POST", "/url", {"url": "file://" + os.path.abspath(page)})
    tasks, methods, configs = 6, 2, 2
    external = wd.s("POST", "/execute/sync", {"script": (
        "return performance.getEntriesByType('resource').map(e => e.name)"
        ".filter(n => !n.startsWith('file:') && !n.startsWith('data:'));"), "args": []})
    check(external == [], "nothing loaded from elsewhere %s" % external)
    for measure in ("recall_at_100p", "pr_auc", "edge_precision", "places_per_node"):
        strip = wd.find('svg.strip[data-measure="%s"]' % measure)
        dots = wd.find_all("circle.task", strip)
        means = wd.find_all("line.mean", strip)
        check(len(dots) == tasks * methods, "%s: one dot per task and method (%d)" % (measure, len(dots)))
        check(len(means) == configs * methods, "%s: one mean per configuration and method (%d)" % (measure, len(means)))
    curves = wd.find_all("svg.pr polyline.curve")
    check(len(curves) == tasks * methods, "one PR curve per task and method (%d)" % len(curves))
    check(len(wd.find_all("svg.pr")) == configs, "one PR plot per configuration")
    legend = wd.find_all("#legend .method")
    check(len(legend) == methods, "one legend entry per method (%d)" % len(legend))
    thresholds = wd.find_all("svg.threshold")
    check(len(thresholds) == 3, "R@100P, PR AUC and edge precision against the threshold (%d)" % len(thresholds))
    for t in thresholds:
        check(len(wd.find_all("polyline.series", t)) == methods, "a line per method against the threshold")
    rows = wd.find_all("#table tr")
    check(len(rows) == 1 + configs * methods, "the table: a row per configuration and method (%d)" % (len(rows) - 1))
    entries = wd.browser_log()
    severe = [e for e in entries if e.get("level") == "SEVERE"]
    check(not severe, "no SEVERE console entries %s" % severe)


def main(argv):
    if len(argv) != 3:
        print(__doc__)
        return 2
    bin_dir = argv[2]
    for exe in (rb.CHROMIUM, rb.CHROMEDRIVER):
        if not os.access(exe, os.X_OK):
            print("FAIL: %s is missing (scripts/setup installs chromium and chromium-driver)" % exe)
            return 1
    tmp = tempfile.mkdtemp(prefix="splintr_sweep_browser_")
    profile = tempfile.mkdtemp(prefix="splintr_chromium_")
    driver = None
    wd = None
    try:
        sweep = os.path.join(tmp, "sweep")
        subprocess.run([os.path.join(bin_dir, "testbed_sweep_fixture"), sweep], check=True, timeout=120)
        p = subprocess.run([os.path.join(bin_dir, "splintr-sim"), "aggregate", sweep], stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, timeout=120)
        print(p.stdout.decode(errors="replace"))
        check(p.returncode == 0, "splintr-sim aggregate exits 0")
        page = os.path.join(sweep, "sweep.html")
        check(os.path.exists(page) and os.path.exists(os.path.join(sweep, "sweep.json")), "sweep.html and sweep.json written")
        port = rb.free_port()
        log = open(os.path.join(profile, "chromedriver.log"), "w+")
        driver = subprocess.Popen([rb.CHROMEDRIVER, "--port=%d" % port], stdout=log, stderr=subprocess.STDOUT)
        wd = rb.WebDriver(port)
        wd.wait_ready()
        wd.start(os.path.join(profile, "profile"))
        check_sweep_page(wd, page)
    except (rb.Failure, subprocess.TimeoutExpired, subprocess.CalledProcessError, OSError, KeyError, ValueError) as e:
        print("FAIL:", e)
        return 1
    finally:
        if wd:
            wd.quit()
        if driver:
            rb.stop_driver(driver)
        shutil.rmtree(tmp, ignore_errors=True)
        shutil.rmtree(profile, ignore_errors=True)
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
