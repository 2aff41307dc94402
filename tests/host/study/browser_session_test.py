#!/usr/bin/env python3
"""A whole study session in a real headless Chromium, driven through chromedriver's WebDriver
HTTP API (standard library only): the experimenter starts the four trials of a participant (short
simulations), the participant answers every form by clicking, the database holds every answer,
and killing the server in the middle of a form loses no answer the page had shown as saved.

usage: browser_session_test.py --hri PATH [--chromium /usr/bin/chromium]
       [--chromedriver /usr/bin/chromedriver] [--work DIR]
"""
import argparse
import json
import os
import random
import re
import shutil
import signal
import socket
import sqlite3
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request

ELEMENT = "element-6066-11e4-a52e-4f735466cecf"
# /work/.library/env/machines/cpp.md, "Known to work" (plus a fresh --user-data-dir).
CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                  "--disable-background-networking", "--disable-component-update", "--disable-sync",
                  "--window-size=1200,1600"]


class WebDriverError(Exception):
    pass


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Browser:
    def __init__(self, chromedriver, chromium, profile, log):
        self.port = free_port()
        self.proc = subprocess.Popen([chromedriver, f"--port={self.port}"], stdout=log,
                                     stderr=subprocess.STDOUT)
        self.base = f"http://127.0.0.1:{self.port}"
        for _ in range(200):
            try:
                if self.call("GET", "/status").get("ready"):
                    break
            except (OSError, WebDriverError):
                pass
            time.sleep(0.05)
        else:
            raise RuntimeError("chromedriver did not become ready")
        caps = {"capabilities": {"alwaysMatch": {"browserName": "chrome", "goog:chromeOptions": {
            "binary": chromium, "args": CHROMIUM_FLAGS + [f"--user-data-dir={profile}"]}}}}
        self.session = self.call("POST", "/session", caps)["sessionId"]

    def call(self, method, path, body=None):
        data = json.dumps(body).encode() if body is not None else None
        req = urllib.request.Request(self.base + path, data=data, method=method,
                                     headers={"Content-Type": "application/json"})
        try:
            with urllib.request.urlopen(req, timeout=120) as r:
                return json.loads(r.read())["value"]
        except urllib.error.HTTPError as e:
            raise WebDriverError(json.loads(e.read()).get("value", {}).get("message", str(e)))

    def s(self, method, path, body=None):
        return self.call(method, f"/session/{self.session}{path}", body)

    def go(self, url):
        self.s("POST", "/url", {"url": url})

    def find(self, css):
        return self.s("POST", "/element", {"using": "css selector", "value": css})[ELEMENT]

    def js(self, script, *args):
        return self.s("POST", "/execute/sync", {"script": script, "args": list(args)})

    def click(self, css):
        for _ in range(50):  # the experimenter table is redrawn every second: retry stale ones
            try:
                return self.s("POST", f"/element/{self.find(css)}/click", {})
            except WebDriverError as e:
                if "stale" not in str(e) and "no such element" not in str(e):
                    raise
                time.sleep(0.1)
        raise RuntimeError(f"cannot click {css}")

    def text(self, css):
        try:
            return self.s("GET", f"/element/{self.find(css)}/text")
        except WebDriverError:
            return None

    def wait(self, what, predicate, timeout=120):
        t0 = time.time()
        while time.time() - t0 < timeout:
            v = predicate()
            if v:
                return v
            time.sleep(0.1)
        raise RuntimeError(f"timed out waiting for {what}")

    def close(self):
        try:
            self.call("DELETE", f"/session/{self.session}")
        finally:
            self.proc.terminate()
            self.proc.wait(timeout=20)


class Server:
    def __init__(self, hri, db, log):
        self.proc = subprocess.Popen([hri, "study", "serve", "--db", db, "--port", "0",
                                      "--trial-duration", "1.5", "--scenario", "reach-across"],
                                     stdout=subprocess.PIPE, stderr=log, text=True)
        for line in self.proc.stdout:
            m = re.search(r"experimenter page: (http://[0-9.]+:\d+)(/e/[0-9a-f]{32})", line)
            if m:
                self.base, self.experimenter = m.group(1), m.group(1) + m.group(2)
                return
        raise RuntimeError("server did not print its experimenter page")

    def kill(self):
        self.proc.send_signal(signal.SIGKILL)  # no clean shutdown: a crash
        self.proc.wait(timeout=20)

    def stop(self):
        self.proc.send_signal(signal.SIGTERM)
        assert self.proc.wait(timeout=60) == 0, "server did not stop cleanly on SIGTERM"


def db_answers(db, code):
    with sqlite3.connect(db) as c:
        return {(f, i): v for f, i, v in
                c.execute("SELECT form, item, value FROM answers WHERE code = ?", (code,))}


def check(cond, message):
    if not cond:
        raise AssertionError(message)
    print(f"ok: {message}")


def questions(browser, form):
    """(item, [values]) of every question of a form section, in page order."""
    return browser.js(
        "return [...document.querySelectorAll('#form-' + arguments[0] + ' .q')].map(q => "
        "[q.dataset.item, [...q.querySelectorAll('input')].map(i => Number(i.value))]);", form)


def answer(browser, form, item, value):
    browser.click(f'input[name="{form}:{item}"][value="{value}"]')
    st = f"#q-{form}-{item} .st"
    return browser.wait(f"{form}:{item} saved", lambda: (browser.text(st) or "").startswith(
        ("saved", "not saved")) and browser.text(st))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--hri", required=True)
    ap.add_argument("--chromium", default="/usr/bin/chromium")
    ap.add_argument("--chromedriver", default="/usr/bin/chromedriver")
    ap.add_argument("--work")
    args = ap.parse_args()
    for exe in (args.chromium, args.chromedriver):
        if not shutil.which(exe):
            print(f"error: {exe} not found (Debian: chromium chromium-driver; ./dev.sh deps)")
            return 2
    work = args.work or tempfile.mkdtemp(prefix="hri-study-browser-")
    os.makedirs(work, exist_ok=True)
    db = os.path.join(work, "study.sqlite")
    for suffix in ("", "-wal", "-shm"):
        if os.path.exists(db + suffix):
            os.remove(db + suffix)
    profile = tempfile.mkdtemp(prefix="profile-", dir=work)  # a new, empty user-data-dir
    log = open(os.path.join(work, "processes.log"), "w")
    subprocess.run([args.hri, "study", "plan", "--participants", "2", "--seed", "5", "--db", db],
                   check=True, stdout=log)
    rng = random.Random(5)
    server = Server(args.hri, db, log)
    browser = Browser(args.chromedriver, args.chromium, profile, log)
    t0 = time.time()
    try:
        browser.go(server.experimenter)
        code = browser.wait("participant rows", lambda: browser.js(
            "const r = document.querySelector('#rows tr'); return r && r.id.slice(4);"))
        other = browser.js("return document.querySelectorAll('#rows tr')[1].id.slice(4);")
        page_path = browser.js(f"return document.getElementById('page-{code}').pathname;")
        expected = {}  # (form in the DB, item) -> value
        with sqlite3.connect(db) as c:
            conditions = [r[0] for r in c.execute(
                "SELECT condition FROM schedule WHERE code = ? ORDER BY slot", (code,))]
        for slot in range(4):
            form = str(slot + 1)
            browser.go(server.experimenter)
            browser.click(f"#start-{code}-{slot}")
            browser.wait(f"trial {form} done",
                         lambda: browser.text(f"#status-{code}-{slot}") == "done")
            browser.go(server.base + page_path)
            browser.wait(f"form {form}", lambda: browser.js(
                f"return !!document.getElementById('form-{form}')"))
            qs = questions(browser, form)
            check(len(qs) == 16, f"form {form} asks 6 NASA-TLX subscales and 10 semantic items")
            missing = browser.js(f"return document.getElementById('summary-{form}').dataset.missing")
            check(missing == "16", f"form {form} shows all 16 answers as missing before any")
            kill_after = 8 if slot == 1 else None
            for k, (item, values) in enumerate(qs):
                if k == kill_after:
                    # Half a form is answered (and shown as saved): the server crashes.
                    server.kill()
                    stored = db_answers(db, code)
                    want = {key: v for key, v in expected.items()}
                    check(stored == want, f"after SIGKILL mid-form the DB holds all {len(want)} "
                                          "answers the page showed as saved, and only those")
                    status = answer(browser, form, item, values[0])
                    check(status.startswith("not saved"),
                          "an answer given while the server is down is shown as not saved")
                    server = Server(args.hri, db, log)
                    browser.go(server.base + page_path)
                    browser.wait(f"form {form} again", lambda: browser.js(
                        f"return !!document.getElementById('form-{form}')"))
                    restored = browser.js(
                        f"return [...document.querySelectorAll('#form-{form} input:checked')]"
                        ".map(i => i.name + '=' + i.value);")
                    check(len(restored) == kill_after, "the reloaded page shows the saved answers")
                    missing = browser.js(
                        f"return document.getElementById('summary-{form}').dataset.missing")
                    check(missing == str(16 - kill_after), "and the missing ones as missing")
                    check(browser.js(f"return document.querySelectorAll('#form-{form} "
                                     ".q.missing').length") == 16 - kill_after,
                          "each missing question is marked on the form")
                value = rng.choice(values)
                status = answer(browser, form, item, value)
                if status != "saved":
                    raise AssertionError(f"{form}:{item}={value}: {status}")
                expected[(conditions[slot], item)] = float(value)
            missing = browser.js(f"return document.getElementById('summary-{form}').dataset.missing")
            check(missing == "0", f"form {form}: nothing missing after answering all")
        # After the fourth trial: the 15 pairwise comparisons of the weighted NASA-TLX.
        browser.wait("weights form", lambda: browser.js(
            "return !!document.getElementById('form-weights')"), timeout=30)
        qs = questions(browser, "weights")
        check(len(qs) == 15, "the weights form asks the 15 pairwise comparisons")
        for item, values in qs:
            value = rng.choice(values)
            if answer(browser, "weights", item, value) != "saved":
                raise AssertionError(f"weights:{item} not saved")
            expected[("weights", item)] = float(value)
        # The other participant's page shows none of this participant's forms.
        with sqlite3.connect(db) as c:
            other_token = c.execute("SELECT token FROM participants WHERE code = ?",
                                    (other,)).fetchone()[0]
        browser.go(server.base + "/p/" + other_token)
        browser.wait("other page", lambda: browser.text("#status") not in (None, "Loading…"))
        check(browser.js("return document.querySelectorAll('section').length") == 0,
              "the other participant's page has no forms (no trial run for them)")
        server.stop()
        stored = db_answers(db, code)
        check(stored == expected, f"the DB holds every one of the {len(expected)} answers given")
        with sqlite3.connect(db) as c:
            trials = c.execute("SELECT condition, status, mode, length(report_json), "
                               "length(log_csv), report_json FROM trials WHERE code = ?",
                               (code,)).fetchall()
        check(sorted(t[0] for t in trials) == sorted(conditions) and
              all(t[1] == "done" and t[2] == "simulation" for t in trials),
              "four trials, one per condition, ran in simulation")
        for cond, _, _, report_len, log_len, report in trials:
            r = json.loads(report)
            behaviour = {"DN": "B1", "DF": "B2", "AN": "B3", "AF": "B4"}[cond]
            check(r["behaviour"] == behaviour and log_len > 100,
                  f"trial {cond}: report of {behaviour} ({report_len} B) and log ({log_len} B) "
                  "stored beside the answers")
        out = subprocess.run([args.hri, "study", "analyse", "--db", db, "--out",
                              os.path.join(work, "analysis")], capture_output=True, text=True)
        with open(os.path.join(work, "analysis", "analysis.json")) as f:
            analysis = json.load(f)["measures"]
        check(out.returncode == 0 and
              analysis["tlx_weighted"]["descriptives"][conditions[0]]["n"] == 1 and
              len(analysis) == 12, "hri study analyse reads the session (12 measures)")
        print(f"browser session passed in {time.time() - t0:.1f} s")
        return 0
    finally:
        browser.close()
        if server.proc.poll() is None:
            server.kill()
        log.close()


if __name__ == "__main__":
    sys.exit(main())
