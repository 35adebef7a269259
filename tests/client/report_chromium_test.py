"""The --report page in a real headless Chromium (Debian's chromium).

Runs a batch with two meshes and a missing file, opens the page in
Chromium, takes a screenshot (it must show something besides white), and
reads the table back from the DOM Chromium built: one row per file with
its status, thumbnails that are real PNGs, and the totals.
Usage: report_chromium_test.py RIDGELINE CHROMIUM DATA_DIR
"""
import base64
import html.parser
import os
import struct
import subprocess
import sys
import tempfile
import unittest
import zlib

CLIENT, CHROMIUM, DATA = sys.argv[1], sys.argv[2], sys.argv[3]


def chromium(*args):
    profile = tempfile.mkdtemp(prefix="ridgeline_chromium_profile_")
    command = [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu",
               "--disable-quic", "--no-first-run",
               "--disable-background-networking", "--disable-component-update",
               "--disable-sync", f"--user-data-dir={profile}", *args]
    return subprocess.run(command, capture_output=True, text=True, timeout=120)


class TableReader(html.parser.HTMLParser):
    """Rows of table#results as lists of cell texts, plus the images."""

    def __init__(self):
        super().__init__()
        self.section, self.rows, self.foot, self.images = None, [], [], []
        self.in_table = False

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag == "table" and attrs.get("id") == "results":
            self.in_table = True
        elif self.in_table and tag in ("tbody", "tfoot"):
            self.section = tag
        elif self.in_table and tag == "tr" and self.section:
            (self.rows if self.section == "tbody" else self.foot).append([])
        elif self.in_table and tag == "td" and self.section:
            (self.rows if self.section == "tbody" else self.foot)[-1].append("")
        elif self.in_table and tag == "img":
            self.images.append(attrs["src"])

    def handle_endtag(self, tag):
        if tag == "table":
            self.in_table = False

    def handle_data(self, data):
        target = self.rows if self.section == "tbody" else self.foot
        if self.in_table and self.section and target and target[-1]:
            target[-1][-1] += data


def png_size_and_ink(path):
    """(width, height, fraction of non-white pixels) of an 8-bit RGB(A) PNG."""
    with open(path, "rb") as f:
        data = f.read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    at, idat, width, height, channels = 8, b"", 0, 0, 3
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            assert depth == 8
            channels = {2: 3, 6: 4}[colour]
        elif kind == b"IDAT":
            idat += body
        at += 12 + length
    raw, stride = zlib.decompress(idat), width * channels
    previous, ink = bytearray(stride), 0
    for y in range(height):
        kind = raw[y * (stride + 1)]
        row = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            left = row[i - channels] if i >= channels else 0
            up, corner = previous[i], previous[i - channels] if i >= channels else 0
            if kind == 1:
                row[i] = (row[i] + left) & 255
            elif kind == 2:
                row[i] = (row[i] + up) & 255
            elif kind == 3:
                row[i] = (row[i] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                pred = left if pa <= pb and pa <= pc else (up if pb <= pc else corner)
                row[i] = (row[i] + pred) & 255
        ink += sum(1 for x in range(0, stride, channels) if min(row[x:x + 3]) < 200)
        previous = row
    return width, height, ink / (width * height)


class ReportChromiumTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="ridgeline_report_")
        cls.report = os.path.join(cls.dir, "out", "report.html")
        cls.inputs = [os.path.join(DATA, "fandisk.off"), os.path.join(DATA, "block.off"),
                      os.path.join(cls.dir, "missing.off")]
        run = subprocess.run([CLIENT, "detect", "--local", "--progress=false",
                              "--report", cls.report, "--out_dir",
                              os.path.join(cls.dir, "out"), *cls.inputs],
                             capture_output=True, text=True)
        assert run.returncode == 1, run.stderr  # The missing file failed.

    def test_screenshot_shows_the_page(self):
        shot = os.path.join(self.dir, "shot.png")
        result = chromium(f"--screenshot={shot}", "--window-size=1400,900",
                          "file://" + self.report)
        self.assertTrue(os.path.exists(shot), result.stderr)
        width, height, ink = png_size_and_ink(shot)
        self.assertEqual((width, height), (1400, 900))
        # Text, borders and two thumbnails: well above a blank page.
        self.assertGreater(ink, 0.02)

    def test_dom_has_one_row_per_mesh_and_totals(self):
        result = chromium("--dump-dom", "file://" + self.report)
        self.assertEqual(result.returncode, 0, result.stderr)
        table = TableReader()
        table.feed(result.stdout)
        self.assertEqual(len(table.rows), 3)
        files = [row[0] for row in table.rows]
        self.assertEqual(files, self.inputs)
        statuses = [row[2] for row in table.rows]
        self.assertEqual(statuses[:2], ["OK", "OK"])
        self.assertTrue(statuses[2].startswith("NOT_FOUND"), statuses[2])
        self.assertEqual(table.rows[0][3:5], ["6475", "12946"])  # fandisk.off
        self.assertTrue(table.rows[1][9])  # Intake findings, or "clean".
        self.assertEqual(len(table.foot), 1)
        self.assertIn("3 files", table.foot[0][0])
        self.assertEqual(table.foot[0][2], "2 OK, 1 failed")
        self.assertEqual(len(table.images), 2)
        for src in table.images:
            prefix = "data:image/png;base64,"
            self.assertTrue(src.startswith(prefix))
            self.assertEqual(base64.b64decode(src[len(prefix):])[:4], b"\x89PNG")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
