#!/usr/bin/python3
"""The browser test (ctest label `browser`): opens the demo's report.html and replay.html
in headless Chromium (Debian's `chromium`), fails on any JavaScript error or failed
resource, checks that every plot drew (with at least its minimum y span) and that the replay drew the hull at t = 0 and after
seeking to the end, and saves PNG screenshots in OUT_DIR. Then runs LIFT_SCENARIO (a ship's
crane lifting a load in an irregular sea) and checks that its replay draws the crane, the
wire and the hanging load (pixels of each alone), where the run's timeseries.csv puts them
(the load's offset from the hook, the hook at the boom tip in B), and the sea's elevation
at the hull as timeseries.csv's wave_elevation_m. Last, the compare report of
scenarios/anti_heeling.yaml, whose flat pitch the page must draw in at least 0.01 deg.

Each page checks itself (src/output/report_plots.js, replay.js) and writes the result as
JSON into a hidden pre#shipmotion-selfcheck, which --dump-dom returns; its error list is
filled by a collector that is the page's first script (window 'error' events in the capture
phase also report resources that failed to load).

usage: check_pages.py SHIPMOTION OUT_DIR EXPECTED_PLOTS LIFT_SCENARIO
"""
import csv
import json
import os
import re
import shutil
import subprocess
import sys


def chromium():
    for name in ("chromium", "chromium-browser"):
        path = shutil.which(name)
        if path:
            return path
    return None


def run_chromium(browser, args, url):
    # root in a container: the sandbox needs user namespaces; a fresh profile per call
    profile = os.path.join(OUT_DIR, "profile")
    command = [browser, "--headless=new", "--no-sandbox", "--disable-gpu",
               "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
               "--hide-scrollbars", "--no-first-run", "--user-data-dir=" + profile,
               "--timeout=20000"] + args + [url]
    return subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          timeout=180, text=True)


def self_check(browser, path):
    result = run_chromium(browser, ["--dump-dom"], "file://" + path)
    match = re.search(r'<pre id="shipmotion-selfcheck" hidden[^>]*>(.*?)</pre>', result.stdout, re.S)
    if not match:
        fail(f"{path}: the page wrote no self-check (its script did not finish); "
             f"chromium exit {result.returncode}, stderr: {result.stderr[-2000:]}")
    text = match.group(1).replace("&quot;", '"').replace("&lt;", "<").replace("&gt;", ">") \
        .replace("&amp;", "&")
    return json.loads(text)


def screenshot(browser, path, png, height):
    result = run_chromium(browser, ["--window-size=1100,%d" % height, "--screenshot=" + png],
                          "file://" + path)
    if not os.path.exists(png) or os.path.getsize(png) == 0:
        fail(f"{path}: no screenshot written; stderr: {result.stderr[-2000:]}")


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def row_at(rows, t):
    # the row written at time t (the replay's frames are rows: times match to 7 digits)
    row = min(rows, key=lambda r: abs(float(r["time_s"]) - t))
    if abs(float(row["time_s"]) - t) > 1e-5 * max(1.0, abs(t)):
        fail(f"no row of timeseries.csv at t = {t} s")
    return row


def check_minimum_spans(page, check):
    # every y-axis at least its quantity's minimum span (src/output/axis_range.h), so that a
    # flat series is drawn flat
    for i, (span, least) in enumerate(zip(check["y_spans"], check["min_y_spans"])):
        if not span >= least * (1 - 1e-9):
            fail(f"{page}: plot {i} spans {span} on its y-axis, less than its minimum {least}")


def check_flat_pitch_report():
    # compare of scenarios/anti_heeling.yaml (beside LIFT_SCENARIO): its pitch, +-4e-5 deg of
    # integrator noise in the run without control, autoscaled by the page (no model A): the
    # page's own y-range must widen it to 0.01 deg about the data
    scenario = os.path.join(os.path.dirname(LIFT), "anti_heeling.yaml")
    out = os.path.join(OUT_DIR, "anti_heeling")
    run = subprocess.run([SHIPMOTION, "compare", scenario, "--out", out],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if run.returncode != 0:
        fail(f"shipmotion compare {scenario} exited {run.returncode}: {run.stderr}")
    page = os.path.join(out, "report.html")
    check = self_check(browser, page)
    if check["errors"] or check["plots_drawn"] != check["plots_expected"]:
        fail(f"{page}: errors {check['errors']} or plots {check['blank_plots']} blank")
    check_minimum_spans(page, check)
    # the pitch plot: the third time history, after GZ, roll and heave
    if abs(check["y_spans"][3] - 0.01) > 1e-9:
        fail(f"{page}: the pitch plot spans {check['y_spans'][3]} deg, expected 0.01")


def check_lift_replay():
    out = os.path.join(OUT_DIR, "lift")
    run = subprocess.run([SHIPMOTION, "run", LIFT, "--out", out], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    if run.returncode != 0:
        fail(f"shipmotion run {LIFT} exited {run.returncode}: {run.stderr}")
    page = os.path.join(out, "replay.html")
    check = self_check(browser, page)
    print("lift replay.html self-check:", json.dumps(check))
    if check["errors"]:
        fail(f"{page}: JavaScript errors or failed resources: {check['errors']}")
    if check["cranes"] != 1 or check["lifts"] != 1 or "hang" not in check:
        fail(f"{page}: expected one crane and one lift, got {check}")
    hang = check["hang"]
    # a crane's boom and pedestal, a wire a few pixels wide, a box: each drawn alone
    for what, least in (("crane_pixels", 300), ("wire_pixels", 30), ("load_pixels", 300)):
        if hang[what] < least:
            fail(f"{page}: {what} = {hang[what]} at t = {hang['t']} s, expected >= {least}")
    rows = read_rows(os.path.join(out, "timeseries.csv"))
    row = row_at(rows, hang["t"])
    item, crane = hang["item"], hang["crane"]
    # positions travel as 7 significant digits (0.1 mm on 100 m); 1 mm is far below a pixel
    for k, axis in enumerate("xy"):
        want = float(row[f"{item}_offset_{axis}_m"])
        if abs(hang["offset"][k] - want) > 1e-3:
            fail(f"{page}: load drawn {hang['offset'][k]} m from the hook in {axis}, "
                 f"timeseries.csv says {want} m at t = {hang['t']} s")
    for k, axis in enumerate("xyz"):
        want = float(row[f"{crane}_tip_{axis}_m"])
        if abs(hang["hook_in_B"][k] - want) > 1e-3:
            fail(f"{page}: hook drawn at {axis}_B = {hang['hook_in_B'][k]} m, the boom tip is "
                 f"at {want} m (timeseries.csv, t = {hang['t']} s)")
    waves = check["waves"]
    if waves["type"] == "calm" or not waves["at_hull"]:
        fail(f"{page}: the sea of {LIFT} is not drawn: {waves}")
    # components not drawn add at most the sum of their amplitudes; 1 mm for the digits
    bound = 1e-3 + waves["dropped_amplitude"]
    for t, zeta in waves["at_hull"]:
        want = float(row_at(rows, t)["wave_elevation_m"])
        if abs(zeta - want) > bound:
            fail(f"{page}: sea drawn at {zeta} m at the hull at t = {t} s, timeseries.csv's "
                 f"wave_elevation_m is {want} m (bound {bound} m)")
    screenshot(browser, page + "#t=%g" % hang["t"], os.path.join(OUT_DIR, "replay.png"), 900)


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


SHIPMOTION, OUT_DIR, EXPECTED_PLOTS, LIFT = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
browser = chromium()
if browser is None:
    print("shipmotion-deliberate-skip: chromium is not installed (scripts/setup.sh installs "
          "Debian's chromium package); the report and replay were not checked in a browser")
    sys.exit(0)
shutil.rmtree(OUT_DIR, ignore_errors=True)
os.makedirs(OUT_DIR)
demo = os.path.join(OUT_DIR, "demo")
run = subprocess.run([SHIPMOTION, "demo", "--out", demo], stdout=subprocess.PIPE,
                     stderr=subprocess.PIPE, text=True)
if run.returncode != 0:
    fail(f"shipmotion demo exited {run.returncode}: {run.stderr}")

report = os.path.join(demo, "report.html")
check = self_check(browser, report)
print("report.html self-check:", json.dumps(check))
if check["errors"]:
    fail(f"report.html: JavaScript errors or failed resources: {check['errors']}")
if check["plots_expected"] != EXPECTED_PLOTS:
    fail(f"report.html has {check['plots_expected']} plots, expected {EXPECTED_PLOTS}")
if check["plots_drawn"] != EXPECTED_PLOTS:
    fail(f"report.html: plots {check['blank_plots']} drew nothing")
check_minimum_spans("report.html", check)
screenshot(browser, report, os.path.join(OUT_DIR, "report.png"), 5200)

replay = os.path.join(demo, "replay.html")
if not os.path.exists(replay):
    fail("the demo wrote no replay.html")
check = self_check(browser, replay)
print("replay.html self-check:", json.dumps(check))
if check["errors"]:
    fail(f"replay.html: JavaScript errors or failed resources: {check['errors']}")
for when in ("hull_pixels_start", "hull_pixels_end"):
    if check[when] < 500:
        fail(f"replay.html: the hull covers {check[when]} pixels ({when}), expected >= 500")
if check["lifts"] != 0 or check["waves"]["type"] != "calm":
    fail(f"replay.html of the demo: expected no lift and a calm sea, got {check}")
# mid-way through the third crane hand-over (110-130 s): two items on board, one on the hook
screenshot(browser, replay + "#t=121", os.path.join(OUT_DIR, "replay_demo.png"), 900)
check_lift_replay()
check_flat_pitch_report()
print("screenshots in " + OUT_DIR)
