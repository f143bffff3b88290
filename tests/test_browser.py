"""The gallery, the presenter and a 3-D page opened in headless Chromium (Debian's ``chromium``).

Checks: every figure is listed, no image or link is broken, no console error, and the screenshots
are not blank. The presenter and the gallery's filter are driven through the DevTools protocol
(:class:`DevTools`: ``--remote-debugging-pipe``, so no websocket library is needed): key events
with ``Input.dispatchKeyEvent``, the page read back with ``Runtime.evaluate``.
``.ci/run`` installs Chromium when it is missing and sets BSVIZ_REQUIRE_BROWSER=1, so in CI a
missing browser fails instead of skipping.
"""

import base64
import fcntl
import html.parser
import importlib.util
import json
import os
import re
import shutil
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest

from bsviz.app.lessons import all_figures, select
from bsviz.app.walk import walk_of

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
if CHROMIUM is None and os.environ.get("BSVIZ_REQUIRE_BROWSER"):
    raise RuntimeError("BSVIZ_REQUIRE_BROWSER is set but no chromium is installed")
pytestmark = [
    pytest.mark.skipif(CHROMIUM is None, reason="chromium is not installed"),
    pytest.mark.browser,
    pytest.mark.render,
    pytest.mark.slow,
]

PROBE = """<script>
window.addEventListener('load', () => {
  const imgs = [...document.images];
  const broken = imgs.filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.src);
  const ids = [...document.querySelectorAll('figure')].map(f => f.id);
  const pre = document.createElement('pre'); pre.id = 'probe';
  const wide = document.documentElement.scrollWidth > window.innerWidth + 1;
  pre.textContent = JSON.stringify({images: imgs.length, broken, ids, wide});
  document.body.appendChild(pre);
});
</script>"""


def chromium(tmp_path, *args, url):
    profile = tmp_path / "profile"
    cmd = [
        CHROMIUM,
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-background-networking",
        f"--user-data-dir={profile}",
        "--enable-logging=stderr",
        "--v=0",
        "--virtual-time-budget=15000",
        *args,
        url,
    ]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=180)


def console_errors(stderr: str) -> list[str]:
    return [
        line
        for line in stderr.splitlines()
        if "CONSOLE" in line and ("Uncaught" in line or "error" in line.lower())
    ]


def not_blank(png: Path) -> bool:
    from PIL import Image

    img = np.asarray(Image.open(png).convert("L"), dtype=float)
    return img.std() > 5 and (img < 200).mean() > 0.01


class VisibleText(html.parser.HTMLParser):
    """The character data a reader sees (not scripts, styles or attributes)."""

    def __init__(self):
        super().__init__()
        self.parts, self.skip = [], 0

    def handle_starttag(self, tag, attrs):
        self.skip += tag in ("script", "style")

    def handle_endtag(self, tag):
        self.skip -= tag in ("script", "style")

    def handle_data(self, data):
        if not self.skip:
            self.parts.append(data)

    def text(self) -> str:
        return "".join(self.parts)


class Links(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.targets = []

    def handle_starttag(self, tag, attrs):
        for name, value in attrs:
            if name in ("href", "src") and value:
                self.targets.append(value)


def test_gallery_in_chromium(built, tmp_path):
    _, out = built
    index = out / "index.html"
    text = index.read_text()
    parser = Links()
    parser.feed(text)
    assert parser.targets
    for target in parser.targets:  # every link is a local file that exists: offline
        assert "://" not in target, target
        if target.startswith("#"):  # the contents: an element of this page
            assert f'id="{target[1:]}"' in text, f"broken anchor {target}"
        else:
            assert (out / target).exists(), f"broken link {target}"
    probe = out / "_probe.html"
    probe.write_text(text.replace("</body>", PROBE + "</body>"))
    proc = chromium(tmp_path, "--dump-dom", url=probe.as_uri())
    start = proc.stdout.index('<pre id="probe">') + len('<pre id="probe">')
    result = json.loads(proc.stdout[start : proc.stdout.index("</pre>", start)])
    assert result["broken"] == []
    assert sorted(result["ids"]) == sorted(f.id for f in all_figures())
    assert result["images"] >= len(all_figures())
    with_steps = [f.id for f in all_figures() if f.steps is not None]
    assert with_steps and all(f'href="{fid}/step-01.png"' in text for fid in with_steps)
    assert console_errors(proc.stderr) == []
    assert not result["wide"]
    shown = VisibleText()
    shown.feed(text)
    raw = re.search(r"(?<![A-Za-z])[A-Za-z)]+[_^][{(A-Za-z0-9]", shown.text())
    assert raw is None, f"raw notation in the gallery: {raw.group()}"
    present = (out / "present.html").read_text()
    data = present[present.index('id="slides">') + len('id="slides">') :]
    slides = json.loads(data[: data.index("</script>")])
    assert [s["id"] for s in slides] == [f.id for f in all_figures()]
    for slide in slides:
        assert (out / slide["src"]).exists()
        assert all((out / step["src"]).exists() and step["text"] for step in slide["steps"])
    assert sum(len(s["steps"]) for s in slides) == sum(
        walk_of(f).count for f in all_figures() if f.steps is not None
    )
    # a phone: headless Chromium clamps the window to 500 px wide, still one column
    phone = chromium(tmp_path, "--dump-dom", "--window-size=390,844", url=probe.as_uri())
    start = phone.stdout.index('<pre id="probe">') + len('<pre id="probe">')
    assert not json.loads(phone.stdout[start : phone.stdout.index("</pre>", start)])["wide"]
    shot = tmp_path / "gallery.png"
    proc = chromium(tmp_path, f"--screenshot={shot}", "--window-size=1280,1600", url=index.as_uri())
    assert shot.exists(), proc.stderr[-2000:]
    assert not_blank(shot)
    assert console_errors(proc.stderr) == []


def test_interactive_3d_page_in_chromium(built, tmp_path):
    _, out = built
    page = out / "hovey-5.3.html"
    if not page.exists():
        pytest.skip("no 3-D pages: install bsviz[html] (trame-pyvista)")
    assert "hovey-5.3.html" in (out / "index.html").read_text()
    shot = tmp_path / "page.png"
    proc = chromium(tmp_path, f"--screenshot={shot}", "--window-size=900,700", url=page.as_uri())
    assert shot.exists(), proc.stderr[-2000:]
    assert not_blank(shot)
    assert console_errors(proc.stderr) == []


# -- driving Chromium through the DevTools protocol -----------------------------------------------


class DevTools:
    """Headless Chromium with ``--remote-debugging-pipe``: the protocol's JSON messages go in on
    the child's fd 3 and come back on its fd 4, each ended by a NUL byte."""

    def __init__(self, profile: Path, size=(1280, 900)):
        to_r, self.wfd = os.pipe()
        self.rfd, from_w = os.pipe()
        # copies above 2..4 so that the child's dup2 onto 3 and 4 cannot clobber one another
        child_r = fcntl.fcntl(to_r, fcntl.F_DUPFD, 10)
        child_w = fcntl.fcntl(from_w, fcntl.F_DUPFD, 10)

        def wire():
            os.dup2(child_r, 3)
            os.dup2(child_w, 4)

        self.proc = subprocess.Popen(
            [
                CHROMIUM,
                "--headless",
                "--no-sandbox",
                "--disable-gpu",
                "--disable-background-networking",
                "--remote-debugging-pipe",
                f"--user-data-dir={profile}",
                f"--window-size={size[0]},{size[1]}",
                "about:blank",
            ],
            preexec_fn=wire,
            close_fds=False,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
        for fd in (to_r, from_w, child_r, child_w):
            os.close(fd)
        self.buffer = b""
        self.last_id = 0
        self.events: list[dict] = []
        self.session = None
        self.deadline = time.monotonic() + 120

    def _read(self) -> dict:
        while b"\0" not in self.buffer:
            if time.monotonic() > self.deadline:
                raise TimeoutError("chromium did not answer in time")
            chunk = os.read(self.rfd, 1 << 16)
            if not chunk:
                raise RuntimeError("chromium closed the DevTools pipe")
            self.buffer += chunk
        message, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(message)

    def send(self, method: str, browser: bool = False, **params) -> dict:
        self.last_id += 1
        message = {"id": self.last_id, "method": method, "params": params}
        if self.session and not browser:
            message["sessionId"] = self.session
        os.write(self.wfd, json.dumps(message).encode() + b"\0")
        while True:
            reply = self._read()
            if reply.get("id") == self.last_id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error']}")
                return reply.get("result", {})
            self.events.append(reply)

    def wait_for(self, method: str) -> dict:
        while True:
            for k, event in enumerate(self.events):
                if event.get("method") == method:
                    return self.events.pop(k)
            self.events.append(self._read())

    def open(self, url: str) -> None:
        if self.session is None:
            target = self.send("Target.createTarget", browser=True, url="about:blank")
            self.session = self.send(
                "Target.attachToTarget", browser=True, targetId=target["targetId"], flatten=True
            )["sessionId"]
            self.send("Page.enable")
            self.send("Runtime.enable")
        self.send("Page.navigate", url=url)
        self.wait_for("Page.loadEventFired")

    def eval(self, expression: str):
        result = self.send("Runtime.evaluate", expression=expression, returnByValue=True)
        if "exceptionDetails" in result:
            raise RuntimeError(f"{expression}: {result['exceptionDetails']}")
        return result["result"].get("value")

    KEYS = {  # key: (code, Windows virtual key code)
        "ArrowRight": ("ArrowRight", 39),
        "ArrowLeft": ("ArrowLeft", 37),
        "ArrowDown": ("ArrowDown", 40),
        "ArrowUp": ("ArrowUp", 38),
        "PageDown": ("PageDown", 34),
        "PageUp": ("PageUp", 33),
        "Home": ("Home", 36),
        "End": ("End", 35),
        " ": ("Space", 32),
    }

    def press(self, key: str) -> None:
        code, vk = self.KEYS[key]
        common = {"key": key, "code": code, "windowsVirtualKeyCode": vk}
        text = {"text": key} if len(key) == 1 else {}
        self.send("Input.dispatchKeyEvent", type="keyDown", **common, **text)
        self.send("Input.dispatchKeyEvent", type="keyUp", **common)

    def errors(self) -> list[str]:
        """Uncaught exceptions and console errors seen so far."""
        found = []
        for event in self.events:
            if event.get("method") == "Runtime.exceptionThrown":
                found.append(str(event["params"]["exceptionDetails"].get("exception")))
            elif event.get("method") == "Runtime.consoleAPICalled" and event["params"].get(
                "type"
            ) in ("error", "assert"):
                found.append(str(event["params"].get("args")))
        return found

    def screenshot(self, path: Path) -> None:
        data = self.send("Page.captureScreenshot", format="png")["data"]
        path.write_bytes(base64.b64decode(data))

    def close(self) -> None:
        try:
            self.send("Browser.close", browser=True)
        except (RuntimeError, OSError, TimeoutError):
            pass
        os.close(self.wfd)
        os.close(self.rfd)
        try:
            self.proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()


@pytest.fixture
def browser(tmp_path):
    b = DevTools(tmp_path / "profile")
    yield b
    b.close()


# a diagram, an animation, a 3-D surface and two walks, from two documents
CLASS = ["hovey-1.9", "hovey-5.3", "hovey-5.9", "sederberg-5.5", "sederberg-5.6"]
HAS_HTML = importlib.util.find_spec("trame_pyvista") is not None


@pytest.fixture(scope="module")
def classroom(tmp_path_factory):
    """A few figures built with their walkthroughs (and 3-D page), the gallery and presenter."""
    from bsviz.app.build import build_cli

    out = tmp_path_factory.mktemp("classroom")
    code = build_cli(CLASS, str(out), 1, quiet=True, force=True, walks=True, html=HAS_HTML)
    assert code == 0
    return out


STATE = """JSON.stringify({hash: location.hash, src: document.getElementById('figure')
  .getAttribute('src'), text: document.getElementById('text').innerText,
  loaded: document.getElementById('figure').complete
    && document.getElementById('figure').naturalWidth > 0})"""


def state(b: DevTools) -> dict:
    for _ in range(100):  # until the shown image has loaded
        now = json.loads(b.eval(STATE))
        if now["loaded"]:
            return now
        time.sleep(0.05)
    raise AssertionError(f"image {now['src']} did not load")


def test_presenter_keys_steps_and_hash(classroom, browser):
    page = classroom / "present.html"
    assert 'href="present.html"' in (classroom / "index.html").read_text()
    text = page.read_text()
    assert "://" not in text.replace("http://www.w3.org/1998/Math/MathML", "")  # offline
    narration = walk_of(select(["sederberg-5.6"])[0]).narration
    assert len(narration) == 3  # the walk of Figure 5.6's one construction
    browser.open(page.as_uri() + "#sederberg-5.6/1")
    now = state(browser)
    assert now["hash"] == "#sederberg-5.6/1"
    assert now["src"] == "sederberg-5.6/step-01.png"
    assert narration[0] in now["text"] and narration[1] not in now["text"]
    seen = [now["text"]]
    for key, step in [
        ("ArrowRight", 2),
        ("PageDown", 3),
        ("PageUp", 2),
        (" ", 3),
        ("ArrowLeft", 2),
    ]:
        browser.press(key)
        now = state(browser)
        assert now["hash"] == f"#sederberg-5.6/{step}", key
        assert now["src"] == f"sederberg-5.6/step-{step:02d}.png", key
        assert narration[step - 1] in now["text"], key
        seen.append(now["text"])
    assert len(set(seen[:3])) == 3  # the narration changes with the step
    # Home: the first figure, its caption; ← there stays; → reaches the next figure
    browser.press("Home")
    now = state(browser)
    first = select([CLASS[0]])[0]
    assert now["hash"] == f"#{CLASS[0]}" and now["src"] == f"{CLASS[0]}.png"
    assert "Fig. 1.9" in now["text"] and "_{" not in now["text"] and "^{" not in now["text"]
    browser.press("ArrowLeft")
    assert state(browser)["hash"] == f"#{first.id}"
    browser.press("ArrowDown")  # a whole figure on (hovey-1.9 has walk steps of its own)
    browser.press("ArrowDown")
    now = state(browser)
    assert now["hash"] == "#hovey-5.9" and now["src"] == "hovey-5.9.gif"  # the animation plays
    # End: the last step of the last figure; one more → stays there; ← from a figure's first
    # screen goes to the previous figure's last step
    browser.press("End")
    assert state(browser)["hash"] == f"#sederberg-5.6/{len(narration)}"
    browser.press("ArrowRight")
    assert state(browser)["hash"] == f"#sederberg-5.6/{len(narration)}"
    browser.press("ArrowUp")
    assert state(browser)["hash"] == "#sederberg-5.5"
    browser.press("ArrowLeft")
    steps_55 = len(list((classroom / "sederberg-5.5").glob("step-*.png")))
    steps_59 = len(list((classroom / "hovey-5.9").glob("step-*.png")))
    assert state(browser)["hash"] == (f"#hovey-5.9/{steps_59}" if steps_59 else "#hovey-5.9")
    browser.press("ArrowRight")
    browser.press("ArrowRight")
    assert state(browser)["hash"] == "#sederberg-5.5/1" and steps_55 > 1
    # the address typed by hand opens that screen
    browser.eval("location.hash = '#sederberg-5.6/2'")
    time.sleep(0.2)
    now = state(browser)
    assert now["src"] == "sederberg-5.6/step-02.png" and narration[1] in now["text"]
    assert browser.errors() == []
    shot = classroom / "present-shot.png"
    browser.screenshot(shot)
    assert not_blank(shot)


RAW = r"/(^|[^A-Za-z])[A-Za-z)]+[_^][{(A-Za-z0-9]/"  # N_i, B_{0, )^(2 in the visible text

GALLERY = (
    """JSON.stringify({
  text: document.body.innerText,
  raw: (document.body.innerText.match(RAW) || [null])[0],
  math: document.querySelectorAll('figcaption math').length,
  toc: [...document.querySelectorAll('nav.toc a')].map(a => {
    const t = document.getElementById(decodeURIComponent(a.hash.slice(1)));
    return [a.getAttribute('href'), !!t && t.querySelectorAll('figure').length];
  }),
  shown: [...document.querySelectorAll('figure')].filter(f => f.offsetParent !== null)
    .map(f => f.id),
  sections: [...document.querySelectorAll('section')].filter(s => s.offsetParent !== null)
    .map(s => s.id),
  count: document.getElementById('shown').textContent})"""
).replace("RAW", RAW)


def test_gallery_math_contents_and_filter(classroom, browser):
    browser.open((classroom / "index.html").as_uri())
    page = json.loads(browser.eval(GALLERY))
    assert page["raw"] is None, page["raw"]
    assert "_{" not in page["text"] and "^{" not in page["text"]
    assert page["math"] >= 5  # hovey-1.9's caption alone has several terms
    assert sorted(page["shown"]) == sorted(CLASS)
    # every entry of the contents leads to a section holding figures
    assert len(page["toc"]) == 5  # two documents, three chapters
    assert all(n for _, n in page["toc"]), page["toc"]
    # typing in the filter hides the other cards, and the sections left empty
    browser.eval("document.getElementById('filter').focus()")
    browser.send("Input.insertText", text="Böhm")
    page = json.loads(browser.eval(GALLERY))
    assert page["shown"] == ["sederberg-5.6"], page["shown"]
    assert page["sections"] == ["doc-sederberg"]
    assert page["count"] == f"1 of {len(CLASS)} shown"
    # the caption's notation is searchable in its Unicode form and in its source form
    for query, hits in [("p₀₀", ["hovey-5.3"]), ("t_{i+p", ["hovey-1.9"]), ("zzz", [])]:
        browser.eval("{ const b = document.getElementById('filter'); b.value = ''; b.focus(); }")
        browser.send("Input.insertText", text=query)
        assert json.loads(browser.eval(GALLERY))["shown"] == hits, query
    browser.eval(
        "{ const b = document.getElementById('filter'); b.value = '';"
        " b.dispatchEvent(new Event('input')); }"
    )
    assert sorted(json.loads(browser.eval(GALLERY))["shown"]) == sorted(CLASS)
    assert browser.errors() == []


@pytest.mark.skipif(not HAS_HTML, reason="no 3-D pages: install bsviz[html] (trame-pyvista)")
def test_3d_page_has_id_caption_and_link_back(classroom, browser):
    spec = select(["hovey-5.3"])[0]
    browser.open((classroom / "hovey-5.3.html").as_uri())
    for _ in range(100):  # the bar is put back after vtk.js empties the page
        if browser.eval("!!document.getElementById('bsviz-heading')"):
            break
        time.sleep(0.05)
    assert browser.eval("document.title") == "hovey-5.3 — Surface at 2¹ evaluation intervals"
    bar = browser.eval("document.getElementById('bsviz-heading').innerText")
    assert "hovey-5.3" in bar and spec.title.split(" at ")[0] in bar and "nine points" in bar
    back = browser.eval("document.querySelector('#bsviz-heading a').getAttribute('href')")
    assert back == "index.html#hovey-5.3"
    assert 'id="hovey-5.3"' in (classroom / "index.html").read_text()
    time.sleep(1)  # vtk.js draws; the bar is still there
    assert browser.eval("document.querySelectorAll('#bsviz-heading').length") == 1
    shot = classroom / "page3d.png"
    browser.screenshot(shot)
    assert not_blank(shot)
