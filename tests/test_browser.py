"""The gallery and a 3-D page opened in headless Chromium (Debian's ``chromium``).

Checks: every figure is listed, no image or link is broken, no console error, and the screenshots
are not blank. ``.ci/run`` installs Chromium when it is missing and sets BSVIZ_REQUIRE_BROWSER=1,
so in CI a missing browser fails instead of skipping.
"""

import html.parser
import json
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from bsviz.app.lessons import all_figures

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
