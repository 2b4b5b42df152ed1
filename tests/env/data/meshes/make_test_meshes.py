#!/usr/bin/env python3
"""Writes the small mesh fixtures of tests/env/world/mesh_file_test.cpp and friends (and the mesh
fuzz target's seeds). Deterministic; run from anywhere: python3 make_test_meshes.py."""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))

# A 2 x 1 x 0.5 m box centred at the origin: 8 corners, 6 faces counter-clockwise from outside.
HX, HY, HZ = 1.0, 0.5, 0.25
CORNERS = [(sx * HX, sy * HY, sz * HZ) for sz in (-1, 1) for sy in (-1, 1) for sx in (-1, 1)]
QUADS = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]


def triangles(corners=CORNERS, offset=(0.0, 0.0, 0.0), scale=1.0):
    out = []
    for a, b, c, d in QUADS:
        for tri in ((a, b, c), (a, c, d)):
            out.append([tuple(scale * (corners[i][k] + offset[k]) for k in range(3)) for i in tri])
    return out


def normal(t):
    u = [t[1][k] - t[0][k] for k in range(3)]
    v = [t[2][k] - t[0][k] for k in range(3)]
    n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    length = sum(x * x for x in n) ** 0.5
    return tuple(x / length for x in n) if length > 0 else (0.0, 0.0, 0.0)


def write(name, data, mode="w"):
    with open(os.path.join(HERE, name), mode + ("b" if isinstance(data, bytes) else "")) as f:
        f.write(data)


def stl_binary(tris):
    out = bytearray(b"peacock-bench test mesh (binary STL)".ljust(80, b" "))
    out += struct.pack("<I", len(tris))
    for t in tris:
        out += struct.pack("<3f", *normal(t))
        for p in t:
            out += struct.pack("<3f", *p)
        out += struct.pack("<H", 0)
    return bytes(out)


def stl_ascii(tris, name="box"):
    lines = [f"solid {name}"]
    for t in tris:
        lines.append("  facet normal %g %g %g" % normal(t))
        lines.append("    outer loop")
        lines += ["      vertex %g %g %g" % p for p in t]
        lines.append("    endloop")
        lines.append("  endfacet")
    lines.append(f"endsolid {name}")
    return "\n".join(lines) + "\n"


def obj_quads():
    lines = ["# peacock-bench test mesh: the box as six quads (triangulated on load)"]
    lines += ["v %g %g %g" % c for c in CORNERS]
    lines += ["f %d %d %d %d" % tuple(i + 1 for i in q) for q in QUADS]
    return "\n".join(lines) + "\n"


def dae(meshes, unit):
    """meshes: [(name, triangles)]; unit: metres per file unit."""
    geometries, nodes = [], []
    for name, tris in meshes:
        flat = " ".join("%g" % x for t in tris for p in t for x in p)
        indices = " ".join(str(i) for i in range(3 * len(tris)))
        geometries.append(f"""    <geometry id="{name}-mesh" name="{name}">
      <mesh>
        <source id="{name}-positions">
          <float_array id="{name}-positions-array" count="{9 * len(tris)}">{flat}</float_array>
          <technique_common>
            <accessor source="#{name}-positions-array" count="{3 * len(tris)}" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="{name}-vertices"><input semantic="POSITION" source="#{name}-positions"/></vertices>
        <triangles count="{len(tris)}">
          <input semantic="VERTEX" source="#{name}-vertices" offset="0"/>
          <p>{indices}</p>
        </triangles>
      </mesh>
    </geometry>""")
        nodes.append(f"""      <node id="{name}" name="{name}"><instance_geometry url="#{name}-mesh"/></node>""")
    return f"""<?xml version="1.0" encoding="utf-8"?>
<!-- peacock-bench test mesh (tests/env/data/meshes/make_test_meshes.py) -->
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset>
    <created>2000-01-01T00:00:00</created><modified>2000-01-01T00:00:00</modified>
    <unit meter="{unit}" name="unit"/>
    <up_axis>Z_UP</up_axis>
  </asset>
  <library_geometries>
{chr(10).join(geometries)}
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene" name="scene">
{chr(10).join(nodes)}
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
"""


write("box_binary.stl", stl_binary(triangles()))
# The same box as the model:// mesh of ../models/mesh_crate.
with open(os.path.join(HERE, "..", "models", "mesh_crate", "meshes", "crate.stl"), "wb") as f:
    f.write(stl_binary(triangles()))
write("box_ascii.stl", stl_ascii(triangles()))
write("box_quads.obj", obj_quads())
# The same box in centimetres: the file's <unit meter="0.01"> must bring it back to metres.
write("box_cm.dae", dae([("box", triangles(scale=100.0))], 0.01))
write("two_parts.dae", dae([("left", triangles(offset=(-3.0, 0.0, 0.0))),
                            ("right", triangles(offset=(3.0, 0.0, 0.0)))], 1.0))
write("open_sheet.obj", "# one 2 x 2 m square in z = 0: an open surface\n"
      "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3\nf 1 3 4\n")
write("inside_out.obj", "# the box with every face reversed: a cave shell, solid outside\n" +
      "\n".join("v %g %g %g" % c for c in CORNERS) + "\n" +
      "\n".join("f %d %d %d %d" % tuple(i + 1 for i in reversed(q)) for q in QUADS) + "\n")
write("degenerate.stl", stl_ascii([[(0, 0, 0), (1, 0, 0), (2, 0, 0)],
                                   [(0, 0, 0), (0, 0, 0), (0, 1, 0)]], "degenerate"))
write("nan_vertex.obj", "# a vertex that is not a number\nv nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
write("not_collada.dae", "<?xml version=\"1.0\"?>\n<COLLADA version=\"1.4.1\"><library_geometries>"
      "<geometry id=\"g\"><mesh><source id=\"s\"><float_array id=\"a\" count=\"3\">0 0\n")
write("box.ply", "ply\nformat ascii 1.0\nelement vertex 0\nend_header\n")

# Seeds of the mesh_file fuzz target: a format byte (0 STL, 1 OBJ, 2 COLLADA), then the file.
CORPUS = os.path.join(HERE, "..", "..", "..", "fuzz", "corpus", "mesh")
os.makedirs(CORPUS, exist_ok=True)
for fmt, name in [(0, "box_binary.stl"), (0, "box_ascii.stl"), (0, "degenerate.stl"),
                  (1, "box_quads.obj"), (1, "open_sheet.obj"), (1, "inside_out.obj"),
                  (2, "box_cm.dae"), (2, "two_parts.dae")]:
    with open(os.path.join(HERE, name), "rb") as f:
        data = bytes([fmt]) + f.read()
    with open(os.path.join(CORPUS, name.replace(".", "_")), "wb") as f:
        f.write(data)
