#!/usr/bin/env python3
"""Writes the seed inputs of tests/fuzz/corpus/<target>/seed_* from tests/data and small
hand-made requests (API.md examples). Inputs found by fuzzing are kept beside them as
crash_* / hang_*; this script never touches those. Run from anywhere: make_seeds.py
[path/to/sketchlift] (with the binary, the skeleton_request seeds also get the skeleton
`sketchlift render-contours` writes for tests/data/rigs/RiggedFigure.glb)."""
import base64, json, pathlib, re, struct, subprocess, sys, tempfile

here = pathlib.Path(__file__).resolve().parent
data = here.parent / "data"
corpus = here / "corpus"


def put(target, name, payload):
    d = corpus / target
    d.mkdir(parents=True, exist_ok=True)
    if isinstance(payload, str):
        payload = payload.encode()
    (d / ("seed_" + name)).write_bytes(payload)


def svg_head(path, paths):
    """The first `paths` <path> elements of a drawing, closed as a document."""
    text = path.read_text()
    head = text[: text.index("<path")]
    elems = re.findall(r"<path[^>]*/>", text)[:paths]
    return head + "".join(elems) + "</svg>"


square = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]
curves = {"curves": [{"id": "bottom", "points": [square[0], square[1]]},
                     {"id": "right", "points": [square[1], square[2]]},
                     {"id": "top", "points": [square[2], square[3]]},
                     {"id": "left", "points": [square[3], square[0]]}],
          "cycles": [["bottom", "right", "top", "left"]],
          "options": {"edge_length": 0.25, "max_seconds": 5, "seed": 1}}
holes = {"curves": [{"id": "o", "points": [[0, 0, 0], [4, 0, 0], [4, 4, 0], [0, 4, 0], [0, 0, 0]]},
                    {"id": "h", "points": [[1, 1, 0], [2, 1, 0], [2, 2, 0], [1, 2, 0], [1, 1, 0]]}],
         "cycles": [["o"], ["h"]], "holes": [[0, 1]]}
put("curves_request", "square.json", json.dumps(curves))
put("curves_request", "holes.json", json.dumps(holes))
put("curves_request", "found.json", json.dumps({"curves": curves["curves"]}))

obj = "".join(f"v {x} {y} {z}\n" for x, y, z in square) + "l 1 2 3 4 1 # ring\nl -1 -3\n"
put("obj", "square.obj", obj)
box = (data / "networks/box.obj").read_text().splitlines()
put("obj", "box_head.obj", "\n".join([l for l in box if l.startswith("v ")][:60] +
                                     ["l " + " ".join(str(i) for i in range(1, 31)), "l 30/1 31 32 -1"]) + "\n")

small_svg = ('<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100" width="200" height="200">'
             '<g transform="translate(5,5) rotate(10) scale(1.5) skewX(3)">'
             '<path d="M10 10 C 20 0 40 0 50 10 S 80 20 90 10 Q 95 40 90 90 T 10 90 A 20 30 15 1 0 10 10 z"/>'
             '<polyline points="1,2 3,4 5,6" stroke="black"/><circle cx="50" cy="50" r="10" stroke="red"/>'
             '<ellipse cx="5" cy="5" rx="2" ry="3" fill="blue"/><rect x="1" y="1" width="9" height="8" rx="2"/>'
             '<line x1="0" y1="0" x2="9" y2="9" stroke="#000"/><use href="#p"/></g>'
             '<defs><polygon id="p" points="0,0 10,0 5,8"/></defs></svg>')
for b, name in ((0, "shapes.svg"), (1, "shapes_filled.svg")):
    put("svg", name, bytes([b]) + small_svg.encode())
for f in ("fish.svg", "boy.svg", "Bunny01.svg"):
    put("svg", f, b"\x00" + svg_head(data / "drawings" / f, 6).encode())

glb = (data / "rigs/RiggedSimple.glb").read_bytes()
json_len = struct.unpack_from("<I", glb, 12)[0]
gltf = json.loads(glb[20:20 + json_len])
bin_chunk = glb[20 + json_len + 8:]
gltf["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(bin_chunk).decode()
gltf_text = json.dumps(gltf)
put("gltf", "RiggedSimple.glb", b"\x01" + glb)
put("gltf", "RiggedSimple.gltf", b"\x00" + gltf_text.encode())

joints = [{"name": "hips", "parent": None, "position": [50, 50, 0]},
          {"name": "knee_l", "parent": "hips", "position": [40, 80, 0]},
          {"name": "knee_r", "parent": "hips", "position": [60, 80, 0]}]
canvas = {"drawing": {"svg": small_svg}, "skeleton": {"joints": joints},
          "options": {"ring_vertices": 12, "symmetric": [["knee_l", "knee_r"]], "max_seconds": 5, "seed": 2}}
put("canvas_request", "svg.json", json.dumps(canvas))
canvas["drawing"] = {"strokes": [[[0, 0], [10, 0], [10, 10], [0, 0]], [[1, 1], [2, 2]]]}
put("canvas_request", "strokes.json", json.dumps(canvas))

pose = {"rig": {"glb_base64": base64.b64encode(glb).decode()}, "drawing": {"svg": small_svg},
        "camera": {"scale": 250.0}, "options": {"candidates": 2, "max_seconds": 5, "seed": 3}}
put("pose_request", "glb.json", b"\x00" + json.dumps(pose).encode())
pose["rig"] = {"gltf": gltf}
pose["drawing"] = {"strokes": [[[0, 0], [10, 0], [10, 10]]]}
put("pose_request", "gltf.json", b"\x00" + json.dumps(pose).encode())


def multipart(boundary, parts):
    out = b""
    for name, ctype, body in parts:
        out += b"--" + boundary + b"\r\nContent-Disposition: form-data; name=\"" + name + b"\""
        out += b"; filename=\"x\"\r\n" if ctype else b"\r\n"
        if ctype:
            out += b"Content-Type: " + ctype + b"\r\n"
        out += b"\r\n" + body + b"\r\n"
    return out + b"--" + boundary + b"--\r\n"


mp = multipart(b"b", [(b"rig", b"model/gltf-binary", glb), (b"drawing", b"image/svg+xml", small_svg.encode())])
put("pose_request", "multipart", b"\x01" + mp)
put("multipart", "two_parts", b"multipart/form-data; boundary=b\n" + mp)
put("multipart", "quoted", b'multipart/form-data; charset=utf-8; boundary="a b"\n' +
    multipart(b"a b", [(b"x", None, b"--a b is not a delimiter here\r\n"), (b"y", b"text/plain", b"")]))


def request(method, path, headers, body=b""):
    head = f"{method} {path} HTTP/1.1\r\nHost: x\r\n" + "".join(f"{k}: {v}\r\n" for k, v in headers)
    return head.encode() + b"\r\n" + body


cj = json.dumps(curves).encode()
put("http", "livez", request("GET", "/livez", []))
put("http", "pipelined", request("GET", "/readyz", []) + request("HEAD", "/metrics", []) +
    request("OPTIONS", "/v1/quadrangulate", [("Origin", "http://a")]))
put("http", "quadrangulate", request("POST", "/v1/quadrangulate?format=obj",
                                     [("Content-Type", "application/json"), ("Content-Length", len(cj)),
                                      ("X-Request-Id", "abc")], cj))
chunked = b"".join(b"%x\r\n%s\r\n" % (len(cj[i:i + 40]), cj[i:i + 40]) for i in range(0, len(cj), 40)) + b"0\r\n\r\n"
put("http", "chunked", request("POST", "/v1/quadrangulate", [("Transfer-Encoding", "chunked")], chunked))
put("http", "obj", request("POST", "/v1/quadrangulate", [("Content-Type", "model/obj"),
                                                          ("Content-Length", len(obj))], obj.encode()))
put("http", "conflicting_length", request("POST", "/v1/quadrangulate",
                                          [("Content-Length", 2), ("Content-Length", 3)], b"{}"))
cv = json.dumps(canvas).encode()
put("http", "canvas", request("POST", "/v1/build-canvas", [("Content-Type", "application/json"),
                                                           ("Content-Length", len(cv)),
                                                           ("Accept", "model/gltf-binary")], cv))
small_mp = multipart(b"zz", [(b"rig", b"model/gltf-binary", glb[:200]), (b"drawing", None, small_svg.encode())])
put("http", "multipart", request("POST", "/v1/pose-from-gesture",
                                 [("Content-Type", "multipart/form-data; boundary=zz"),
                                  ("Content-Length", len(small_mp))], small_mp))


# Hand-written pose files (api/pose_json.h) for the fuzz target's chain rig hips/spine/head.
put("pose_json", "axis_degrees.json", json.dumps(
    {"joints": [{"joint": "spine", "frame": "local", "axis": [0, 0, 1], "degrees": 40},
                {"joint": 2, "frame": "world", "axis": [1, 0, 0], "degrees": -15.5}],
     "root": {"translation": [0.5, 0, -2]}}))
put("pose_json", "quaternion.json", json.dumps(
    {"joints": [{"joint": "hips", "frame": "node", "quaternion": [0, 0.3826834, 0, 0.9238795]},
                {"joint": "joint_3", "quaternion": [1e-9, 0, 0, 1]}]}))
put("pose_json", "empty.json", "{}")

# Strokes: the first M/L paths of the tests/data drawings, as {"strokes": [...]}.
def svg_strokes(path, count):
    strokes = []
    for d in re.findall(r'<path[^>]* d="([^"]*)"', path.read_text())[:count]:
        nums = [float(v) for v in re.findall(r"-?[0-9.]+(?:e-?[0-9]+)?", d)]
        strokes.append([[round(nums[i], 3), round(nums[i + 1], 3)] for i in range(0, len(nums) - 1, 2)][:80])
    return strokes
for f in ("fish.svg", "boy.svg"):
    put("strokes_json", f.replace(".svg", ".json"), json.dumps({"strokes": svg_strokes(data / "drawings" / f, 5)}))
put("strokes_json", "closed.json", json.dumps({"strokes": [[[0, 0], [10, 0], [10, 10], [0, 0]], [[1, 1], [2, 2], [2, 2]]]}))

# Skeletons as build-canvas takes them (the fuzz target supplies the drawing).
put("skeleton_request", "three_joints.json", json.dumps({"joints": joints}))
put("skeleton_request", "chain.json", json.dumps({"joints": [
    {"name": "a", "parent": None, "position": [50, 10, 0]}, {"name": "b", "parent": "a", "position": [50, 50, 5]},
    {"name": "c", "parent": "b", "position": [50, 90, -5]}, {"name": "d", "parent": "b", "position": [90, 50, 0]}]}))
if len(sys.argv) > 1:
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([sys.argv[1], "render-contours", str(data / "rigs/RiggedFigure.glb"), "--height", "100",
                        "-o", tmp + "/f.svg"], check=True, capture_output=True)
        skeleton = json.loads(pathlib.Path(tmp + "/f.json").read_text())
        put("skeleton_request", "RiggedFigure_contours.json", json.dumps({"joints": skeleton["joints"]}))
