"""Static HTML export: the Meshcat animation with `Meshcat.StaticHtml`, which inlines the
viewer's scripts and every command, so the file opens in a browser with no server and no
network.

The page is made to be shown: its title is the result's name (not "Drake MeshCat"), and a
text box in its top left corner names the result and, as the animation plays, the segment on
screen ("stage 4/12: interpolate, leaf set 2, alpha 0.40", then "final path ..."), read from
the viewer's animation clock; a line at the bottom says where play and pause are.
"""

from __future__ import annotations

import html as html_lib
import json
import logging
import re
from pathlib import Path

from ccdrake.errors import ProblemError
from ccdrake.viz.meshcat import animate_playback

log = logging.getLogger(__name__)


_EXTERNAL_REF = re.compile(
    r"<(?:script|link|img|iframe)\b[^>]*\b(?:src|href)\s*=\s*[\"']?\s*(?:https?:)?//", re.IGNORECASE
)


def external_references(html: str) -> list[str]:
    """Tags of an HTML page that load a script, style sheet or frame from a network URL
    (``http://``, ``https://`` or ``//``), localhost included. Empty for a self-contained page."""
    return [m.group(0) for m in _EXTERNAL_REF.finditer(html)]


def export_html(scene, path, out_html, *, title: str | None = None, **options) -> Path:
    """Write the `animate` animation to ``out_html`` as one self-contained HTML file.

    ``options`` are those of `animate` (except ``meshcat``). The page is Meshcat's
    ``StaticHtml``: the viewer's scripts and every scene and animation command are inlined, so
    it opens from disk with no server. A page that still loads something from the network is
    reported with a warning (it would not open offline). ``title`` (default: the scene's name)
    is the page title and the first line of its text box (see the module doc).
    """
    from ccdrake.io import atomic_write_text, check_writable

    if "meshcat" in options:
        raise ProblemError("export_html makes its own Meshcat; do not pass meshcat=")
    out = check_writable(out_html, what="HTML file")
    mc = _offline_meshcat()
    try:
        _, pb = animate_playback(scene, path, meshcat=mc, **options)
        html = mc.StaticHtml()
    finally:
        del mc
    name = title or getattr(scene, "name", "") or "ccdrake playback"
    html = with_overlay(html, name, [(s.first / pb.fps, s.label) for s in pb.segments])
    refs = external_references(html)
    if refs:
        log.warning(
            "the exported page loads %d resource(s) from the network: %s", len(refs), refs[:3]
        )
    atomic_write_text(out, html, what="HTML file")
    log.info("wrote %s (%.1f MB)", out, len(html) / 1e6)
    return out


_OVERLAY = """
<div id="ccdrake-overlay" style="position:fixed;left:12px;top:12px;z-index:10;
 font:15px/1.35 system-ui,-apple-system,'Segoe UI',sans-serif;color:#fff;
 background:rgba(20,24,32,0.72);padding:8px 12px;border-radius:6px;pointer-events:none;
 max-width:60vw">
 <div style="font-weight:600">__TITLE__</div><div id="ccdrake-segment">__FIRST__</div></div>
<div style="position:fixed;left:12px;bottom:10px;z-index:10;font:12px system-ui,sans-serif;
 color:#333;background:rgba(255,255,255,0.7);padding:3px 8px;border-radius:4px;
 pointer-events:none">Open Controls &rarr; Animations: play, pause, reset, time, timeScale</div>
<script>
(function () {
  const segments = __SEGMENTS__;  // [start time in s, label], in order
  const box = document.getElementById("ccdrake-segment");
  function show() {
    const a = (typeof viewer !== "undefined") ? viewer.animator : null;
    const t = a ? a.time : 0;
    let label = segments.length ? segments[0][1] : "";
    for (const [t0, text] of segments) { if (t + 1e-6 >= t0) label = text; }
    if (box.textContent !== label) box.textContent = label;
    requestAnimationFrame(show);
  }
  requestAnimationFrame(show);
})();
</script>
"""


def with_overlay(page: str, title: str, segments: list[tuple[float, str]]) -> str:
    """``page`` (Meshcat's static HTML) with ``title`` as its <title> and a text box naming
    it and the segment playing: ``segments`` are (start time, s; label) in order."""
    safe = html_lib.escape(str(title))
    page, n = re.subn(r"<title>.*?</title>", f"<title>{safe}</title>", page, count=1,
                      flags=re.S)
    if not n:
        page = page.replace("<head>", f"<head>\n  <title>{safe}</title>", 1)
    data = json.dumps([[round(float(t), 6), str(label)] for t, label in segments])
    block = (_OVERLAY.replace("__TITLE__", safe)
             .replace("__FIRST__", html_lib.escape(segments[0][1]) if segments else "")
             .replace("__SEGMENTS__", data.replace("</", "<\\/")))
    i = page.rfind("</body>")
    return page[:i] + block + page[i:] if i >= 0 else page + block


def _offline_meshcat():
    """A Meshcat used only to build a page (`export_html`).

    Drake's Meshcat always runs its websocket server (pydrake 1.51 has no server-less mode),
    so this one is kept out of sight: bound to the loopback interface only, on a port the OS
    picks (port 0: never the 7000-7099 range a user's own viewer uses, and no failure when
    those are taken), without the "listening for connections" log line; it lives only while
    the page is built.
    """
    from pydrake.geometry import Meshcat, MeshcatParams

    drake_log = logging.getLogger("drake")
    level = drake_log.level
    drake_log.setLevel(logging.WARNING)
    try:
        return Meshcat(MeshcatParams(host="localhost", port=0))
    finally:
        drake_log.setLevel(level)
