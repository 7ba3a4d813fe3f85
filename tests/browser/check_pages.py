#!/usr/bin/python3
"""The browser test (ctest label `browser`): opens the demo's report.html and replay.html
in headless Chromium (Debian's `chromium`), fails on any JavaScript error or failed
resource, checks that every plot drew and that the replay drew the hull at t = 0 and after
seeking to the end, and saves PNG screenshots in OUT_DIR.

Each page checks itself (src/output/report_plots.js, replay.js) and writes the result as
JSON into a hidden pre#shipmotion-selfcheck, which --dump-dom returns; its error list is
filled by a collector that is the page's first script (window 'error' events in the capture
phase also report resources that failed to load).

usage: check_pages.py SHIPMOTION OUT_DIR EXPECTED_PLOTS
"""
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


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


SHIPMOTION, OUT_DIR, EXPECTED_PLOTS = sys.argv[1], sys.argv[2], int(sys.argv[3])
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
# mid-way through the third crane hand-over (110-130 s): two items on board, one on the hook
screenshot(browser, replay + "#t=121", os.path.join(OUT_DIR, "replay.png"), 900)
print("screenshots in " + OUT_DIR)
