#!/usr/bin/env python3
"""qmcrad-view serves the viewer and the solution on localhost and prints the address.

  check_view.py QMCRAD_VIEW SOLUTION.glb
Starts it on a free port, fetches the printed address's page, its script and the
solution, checks them, stops it; then the error cases: a missing file (exit 4) and a
file that is not a .glb (exit 4).
"""
import subprocess
import sys
import urllib.request

view, glb = sys.argv[1:3]
p = subprocess.Popen([view, glb, "--port", "0", "--camera", "main"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
try:
    line = p.stdout.readline().strip()
    print(line)
    url = line.split(" at ", 1)[1]
    assert url.startswith("http://127.0.0.1:") and "solution=solution.glb" in url and "camera=main" in url, url
    base = url.split("?")[0]
    page = urllib.request.urlopen(url, timeout=10).read().decode()
    assert "viewer.js" in page and "importmap" in page, "not the viewer's page"
    assert b"GLTFLoader" in urllib.request.urlopen(base + "viewer.js", timeout=10).read()
    served = urllib.request.urlopen(base + "solution.glb", timeout=10).read()
    assert served == open(glb, "rb").read(), "the served solution is not the file"
    assert urllib.request.urlopen(base + "three/build/three.module.js", timeout=10).status == 200
finally:
    p.terminate()
    p.wait(timeout=10)
for args, code, text in (([view, "/nonexistent.glb"], 4, "cannot open"), ([view, __file__], 4, "not a glTF binary"),
                         ([view, glb, "--port", "x"], 3, "error")):
    r = subprocess.run(args, capture_output=True, text=True)
    assert r.returncode == code and "qmcrad-view: error:" in r.stderr and text in r.stderr, (args, r.returncode, r.stderr)
print("ok: qmcrad-view serves the page, three.js and the solution; bad input exits 3 or 4")
