#!/usr/bin/env python3
"""report.html in headless Chromium (issue 6), for three pages: a real run's, the one
`BIN_DIR/testbed_report_fixture` renders from hand-made report data (no run), and the one
`BIN_DIR/splintr score` writes for that run taken as a `splintr slam` output and scored against
a TUM trajectory of its truth (issue 19: no walls, the trajectory drawn). Each page loads
with no console error and nothing external, its map has one element per node of its data,
the scorer's wrong edges and false closures are drawn as such, the PR plot has one legend
line per method, and a real WebDriver click on a node shows that node's panel with its
frames and ridge data.

Usage: report_browser_test.py SOURCE_DIR BIN_DIR [--run-dir DIR]

Without --run-dir it runs `BIN_DIR/splintr-sim run` on a six-stop boyd_floor1 scenario in a
temporary directory (the runner writes report.html). It drives Debian's chromium through
chromedriver (W3C WebDriver over HTTP on localhost, Python stdlib only); every HTTP call has
a timeout, and the session and chromedriver are always ended.
"""

import json
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request

CHROMIUM = "/usr/bin/chromium"
CHROMEDRIVER = "/usr/bin/chromedriver"
ELEMENT = "element-6066-11e4-a52e-4f735466cecf"  # W3C web element key
HTTP_TIMEOUT_S = 60


class Failure(Exception):
    pass


def check(cond, what):
    if not cond:
        raise Failure(what)
    print("ok:", what)


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class WebDriver:
    """A minimal W3C WebDriver client over urllib."""

    def __init__(self, port):
        self.base = "http://127.0.0.1:%d" % port
        self.session = None

    def call(self, method, path, body=None, timeout=HTTP_TIMEOUT_S):
        data = None if body is None else json.dumps(body).encode()
        req = urllib.request.Request(self.base + path, data=data, method=method,
                                     headers={"Content-Type": "application/json"})
        try:
            with urllib.request.urlopen(req, timeout=timeout) as r:
                return json.loads(r.read().decode() or "{}").get("value")
        except urllib.error.HTTPError as e:
            text = e.read().decode(errors="replace")
            try:
                v = json.loads(text).get("value", {})
                raise Failure("%s %s: %s: %s" % (method, path, v.get("error"), v.get("message", "")[:300]))
            except ValueError:
                raise Failure("%s %s: HTTP %d %s" % (method, path, e.code, text[:300]))

    def s(self, method, path, body=None):
        return self.call(method, "/session/%s%s" % (self.session, path), body)

    def wait_ready(self, deadline_s=30):
        end = time.monotonic() + deadline_s
        while time.monotonic() < end:
            try:
                v = self.call("GET", "/status", timeout=2)
                if v and v.get("ready"):
                    return
            except (urllib.error.URLError, ConnectionError, OSError, Failure):
                pass
            time.sleep(0.2)
        raise Failure("chromedriver did not become ready within %d s" % deadline_s)

    def start(self, user_data_dir):
        caps = {"capabilities": {"alwaysMatch": {
            "browserName": "chrome",
            "goog:chromeOptions": {
                "binary": CHROMIUM,
                "args": ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                         "--disable-background-networking", "--disable-component-update", "--disable-sync",
                         "--window-size=1400,1000", "--user-data-dir=" + user_data_dir],
            },
            "goog:loggingPrefs": {"browser": "ALL"},
            "timeouts": {"pageLoad": 60000, "script": 30000, "implicit": 0},
        }}}
        v = self.call("POST", "/session", caps, timeout=90)
        self.session = v["sessionId"]

    def quit(self):
        if self.session:
            try:
                self.call("DELETE", "/session/" + self.session, timeout=20)
            except Exception as e:  # the browser may be gone already
                print("warning: ending the session:", e)
            self.session = None

    def find_all(self, css, root=None):
        path = "/elements" if root is None else "/element/%s/elements" % root
        return [e[ELEMENT] for e in self.s("POST", path, {"using": "css selector", "value": css})]

    def find(self, css):
        return self.s("POST", "/element", {"using": "css selector", "value": css})[ELEMENT]

    def browser_log(self):
        # chromedriver's legacy log endpoint (the W3C spec has none).
        for path in ("/se/log", "/log"):
            try:
                return self.s("POST", path, {"type": "browser"}) or []
            except Failure as e:
                last = e
        raise last


def make_run(source_dir, bin_dir, tmp):
    scenario = os.path.join(tmp, "short.yaml")
    with open(scenario, "w") as f:
        f.write("name: report_browser\nseed: 1\nworld: boyd_floor1\nroute: %s\nmax_stops: 6\n"
                % os.path.join(os.path.abspath(source_dir), "assets/routes/boyd_floor1_loop.yaml"))
    run = os.path.join(tmp, "run")
    cmd = [os.path.join(bin_dir, "splintr-sim"), "run", scenario, "--out", run]
    print("running:", " ".join(cmd), flush=True)
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=600)
    print(p.stdout.decode(errors="replace"))
    # A failed expectation exits non-zero but still writes the report; only a crash or bad
    # input (exit 2) without a score is fatal.
    check(os.path.exists(os.path.join(run, "score.json")), "splintr-sim run wrote score.json (exit %d)" % p.returncode)
    return run


def make_scored(bin_dir, tmp, run):
    """The run as `splintr slam` writes it (map.db, config.yaml = the scenario's splintr:
    section, steps.jsonl with made-up timestamps), a TUM trajectory through its truth, and
    `splintr score`'s report of it."""
    slam = os.path.join(tmp, "slam")
    os.makedirs(slam)
    shutil.copy(os.path.join(run, "map.db"), slam)
    shutil.copytree(os.path.join(run, "frames"), os.path.join(slam, "frames"))
    # The scenario's top-level `splintr:` mapping, dedented (no YAML library needed).
    config, inside = [], False
    with open(os.path.join(run, "scenario.yaml"), encoding="utf-8") as f:
        for line in f:
            if not line.startswith(" ") and line.strip():
                inside = line.startswith("splintr:")
                continue
            if inside:
                config.append(line[2:] if line.startswith("  ") else line)
    with open(os.path.join(slam, "config.yaml"), "w", encoding="utf-8") as f:
        f.write("".join(config))
    truth = [json.loads(l) for l in open(os.path.join(run, "truth.jsonl"), encoding="utf-8") if l.strip()]
    trajectory = os.path.join(tmp, "groundtruth.txt")
    with open(os.path.join(slam, "steps.jsonl"), "w") as steps, open(trajectory, "w") as gt:
        gt.write("# ground truth trajectory\n# timestamp tx ty tz qx qy qz qw\n")
        for k, t in enumerate(truth):
            steps.write(json.dumps({"step": k, "timestamp": 10.0 + k, "source": "steps", "hi_images": [],
                                    "images": ["frames/step_%03d_left.png" % k, "frames/step_%03d_right.png" % k]}) + "\n")
            gt.write("%.6f %.4f %.4f 1.2 0 0 0 1\n" % (10.0 + k, t["x"], t["y"]))
    cmd = [os.path.join(bin_dir, "splintr"), "score", "--run", slam, "--truth", trajectory, "--max-gap-s", "2"]
    print("running:", " ".join(cmd), flush=True)
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=600)
    print(p.stdout.decode(errors="replace"))
    report = os.path.join(slam, "report.html")
    check(p.returncode == 0 and os.path.exists(report), "splintr score wrote the report (exit %d)" % p.returncode)
    return report


def make_hand_made(bin_dir, tmp):
    report = os.path.join(tmp, "hand_made.html")
    p = subprocess.run([os.path.join(bin_dir, "testbed_report_fixture"), report], stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, timeout=120)
    print(p.stdout.decode(errors="replace"))
    check(p.returncode == 0 and os.path.exists(report), "testbed_report_fixture wrote the hand-made report")
    return report


DATA_OPEN = '<script type="application/json" id="report-data">'


def page_data(report):
    """The report's data: the JSON in its report-data element."""
    with open(report, encoding="utf-8") as f:
        html = f.read()
    begin = html.index(DATA_OPEN) + len(DATA_OPEN)
    return json.loads(html[begin:html.index("</script>", begin)])


def check_page(wd, report, name):
    print("--- %s: %s" % (name, report), flush=True)
    data = page_data(report)
    nodes = len(data["nodes"])
    score = data["methods"][0]["score"]
    check(nodes >= 1 and nodes == score["nodes"], "%s: the data has %d nodes, as its score" % (name, nodes))
    wd.s("POST", "/url", {"url": "file://" + os.path.abspath(report)})
    check(wd.s("POST", "/execute/sync", {"script": "return document.readyState;", "args": []}) == "complete",
          "the page loaded")
    title = wd.s("GET", "/title")
    check("SPLINTR" in title, "page title %r" % title)

    # Nothing left the page: every resource it loaded is a file: or data: URL.
    resources = wd.s("POST", "/execute/sync", {
        "script": "return performance.getEntriesByType('resource').map(function(e){return e.name;});",
        "args": []})
    external = [r for r in resources if not (r.startswith("data:") or r.startswith("file:"))]
    check(not external, "no external resource loaded %s" % external)

    # One map element per node; the scorer's verdicts drawn as they are.
    map_nodes = wd.find_all("svg#map .map-node")
    check(len(map_nodes) == nodes, "%d map nodes for %d nodes in the data" % (len(map_nodes), nodes))
    wrong = len(wd.find_all("svg#map .map-edge.wrong"))
    check(wrong == len(score["wrong_edges"]), "%d wrong edges drawn, %d listed" % (wrong, len(score["wrong_edges"])))
    closures = len(wd.find_all("svg#map .false-closure"))
    check(closures == len(score["false_matches"]),
          "%d false closures drawn, %d listed" % (closures, len(score["false_matches"])))
    aliased = len(wd.find_all("svg#map .map-node.aliased"))
    want = sum(1 for n in data["scored_nodes"] if len(n["places"]) > 1)
    check(aliased == want, "%d nodes drawn as absorbing several places, %d in the data" % (aliased, want))
    check(len(wd.find_all("svg#map #scale-bar")) == 1, "the map has a scale bar")
    legend = len(wd.find_all("svg#pr-plot .pr-legend"))
    check(legend == len(data["methods"]), "the PR plot has %d legend lines for %d methods" % (legend, len(data["methods"])))
    check(len(wd.find_all("table#score-table tr")) > 10, "the score table is drawn")
    corridors = sum(len(m["score"].get("corridors", [])) for m in data["methods"])
    rows = len(wd.find_all("table#corridors tr.corridor-row"))
    check(rows == corridors, "%d per-corridor rows drawn for %d corridor scores in the data" % (rows, corridors))
    sheets = len(wd.find_all("img#contact-sheet"))
    check(sheets == (1 if data.get("contact_sheet") else 0), "%d contact sheets drawn" % sheets)
    trajectory = data["plan"].get("trajectory", [])
    lines = wd.find_all("svg#map polyline#trajectory")
    check(len(lines) == (1 if trajectory else 0), "%d trajectories drawn for %d points" % (len(lines), len(trajectory)))
    if trajectory:
        points = wd.s("GET", "/element/%s/attribute/points" % lines[0]).split()
        check(len(points) == len(trajectory), "the trajectory has its %d points" % len(trajectory))

    # A real click on a node (the topmost drawn first, in case nodes overlap) shows its panel.
    clicked = None
    for i in reversed(range(nodes)):
        panel = wd.find("#panel-%d" % i)
        check(wd.s("GET", "/element/%s/displayed" % panel) is False, "panel %d hidden before the click" % i)
        try:
            wd.s("POST", "/element/%s/click" % wd.find("#node-%d" % i), {})
        except Failure as e:
            if "intercepted" in str(e):
                print("node %d is covered, trying another: %s" % (i, e))
                continue
            raise
        clicked = (i, panel)
        break
    check(clicked is not None, "a node could be clicked")
    i, panel = clicked
    check(wd.s("GET", "/element/%s/displayed" % panel) is True, "panel %d visible after the click" % i)
    text = wd.s("GET", "/element/%s/text" % panel)
    check(("Node %d" % i) in text, "the panel names node %d" % i)
    check("Fingerprint of step" in text, "the panel shows the node's ridge data")
    imgs = wd.find_all("img", root=panel)
    check(len(imgs) >= 1, "the panel shows the node's frames (%d images)" % len(imgs))
    others = [p for p in wd.find_all(".node-panel") if wd.s("GET", "/element/%s/displayed" % p)]
    check(len(others) == 1, "exactly one panel visible")

    # No console error at any point.
    entries = wd.browser_log()
    severe = [e for e in entries if e.get("level") == "SEVERE"]
    for e in entries:
        print("console:", e.get("level"), e.get("message", "")[:200])
    check(not severe, "no SEVERE console entries %s" % severe)


def stop_driver(driver):
    """Ends chromedriver: terminate, then kill if it does not exit within 10 s."""
    driver.terminate()
    try:
        driver.wait(timeout=10)
    except subprocess.TimeoutExpired:
        driver.kill()
        driver.wait(timeout=10)


def browser_test(pages):
    profile = tempfile.mkdtemp(prefix="splintr_chromium_")
    port = free_port()
    log = open(os.path.join(profile, "chromedriver.log"), "w+")
    driver = subprocess.Popen([CHROMEDRIVER, "--port=%d" % port], stdout=log, stderr=subprocess.STDOUT)
    wd = WebDriver(port)
    try:
        wd.wait_ready()
        wd.start(os.path.join(profile, "profile"))
        for name, report in pages:
            check_page(wd, report, name)
    finally:
        wd.quit()
        stop_driver(driver)
        log.seek(0)
        tail = log.read()[-2000:]
        log.close()
        shutil.rmtree(profile, ignore_errors=True)
        if tail.strip():
            print("chromedriver log tail:\n" + tail)


def main(argv):
    if len(argv) not in (3, 5) or (len(argv) == 5 and argv[3] != "--run-dir"):
        print(__doc__)
        return 2
    source_dir, bin_dir = argv[1], argv[2]
    for exe in (CHROMIUM, CHROMEDRIVER):
        if not os.access(exe, os.X_OK):
            print("FAIL: %s is missing (scripts/setup installs chromium and chromium-driver)" % exe)
            return 1
    tmp = tempfile.mkdtemp(prefix="splintr_report_browser_")
    try:
        run = argv[4] if len(argv) == 5 else make_run(source_dir, bin_dir, tmp)
        browser_test([("run", os.path.join(run, "report.html")), ("hand-made data", make_hand_made(bin_dir, tmp)),
                      ("scored against a trajectory", make_scored(bin_dir, tmp, run))])
    except (Failure, subprocess.TimeoutExpired, OSError, KeyError, ValueError) as e:
        print("FAIL:", e)
        return 1
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
