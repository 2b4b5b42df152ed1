#!/usr/bin/env python3
"""Writes the two mesh worlds of our own and their scenarios (Python 3 stdlib + numpy).

  mesh_office   a 30 x 20 x 3.5 m office floor: a corridor along x, seven rooms off it behind
                2 m doorways, a ramp, a pillar and desks. Walls and slabs are one binary STL,
                ramp and furniture one OBJ, in a Gazebo model folder the world <include>s by
                model:// (the scenario's model_paths points at the folder holding it).
  mesh_tunnel   a 66 m S-shaped cave tunnel: a closed 24-sided tube with inward normals (a cave
                shell: solid outside, free inside), radius 2.6-4.3 m with smooth bumps, capped
                at both ends. COLLADA (.dae, what the world references by a path relative to the
                .world file) and an ASCII STL copy of the same triangles (for format comparison).

Outputs (rerun to regenerate; the bytes are the same on every run):
  env/worlds/mesh_office/mesh_office.world
  env/worlds/mesh_office/models/mesh_office_building/{model.config,model.sdf}
  env/worlds/mesh_office/models/mesh_office_building/meshes/{walls.stl,furniture.obj}
  env/worlds/mesh_tunnel/mesh_tunnel.world
  env/worlds/mesh_tunnel/meshes/{tunnel.dae,tunnel_ascii.stl}
  env/scenarios/mesh_office.yaml, env/scenarios/mesh_tunnel.yaml

Every solid is closed (each edge in exactly two triangles, run in opposite directions) and
oriented: outward normals (positive signed volume) for the office's solids, inward (negative)
for the tunnel shell. Solids of one file touch only face to face (walls stand on the floor
slab), never sharing a vertex, so each closed piece stays a 2-manifold after identical vertices
are joined.

Usage: make_mesh_worlds.py            write every file
       make_mesh_worlds.py --check    read the written files back and check them (exit 1 on a
                                      failure): closedness, orientation, degenerate triangles,
                                      the start and hover points' side and clearance (>= 1 m,
                                      brute-force point-triangle distance), the office's
                                      doorways (a 0.35 m sphere flood from start to goal), the
                                      tunnel's centreline clearance, the SDF URIs.
Needs numpy (Debian python3-numpy: run with /usr/bin/python3 where another python3 lacks it)."""
import math
import re
import struct
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
GENERATOR = "scripts/make_mesh_worlds.py"
OFFICE_DIR = ROOT / "env/worlds/mesh_office"
OFFICE_MODEL = "mesh_office_building"
OFFICE_MODEL_DIR = OFFICE_DIR / "models" / OFFICE_MODEL
TUNNEL_DIR = ROOT / "env/worlds/mesh_tunnel"
SCENARIOS = ROOT / "env/scenarios"
CLEARANCE = 1.0  # m, required at the start and at the hover point

# ----------------------------------------------------------------------------------------------
# Mesh building


class Mesh:
    """Indexed triangles; vertices joined by their rounded coordinates (0.1 mm grid)."""

    def __init__(self):
        self.vertices = []
        self.index = {}
        self.triangles = []
        self.pieces = []  # (name, first triangle, end triangle)

    def vertex(self, p):
        key = tuple(round(float(c), 4) + 0.0 for c in p)  # + 0.0: no "-0.0000"
        found = self.index.get(key)
        if found is None:
            found = len(self.vertices)
            self.index[key] = found
            self.vertices.append(key)
        return found

    def triangle(self, a, b, c):
        self.triangles.append((self.vertex(a), self.vertex(b), self.vertex(c)))

    def quad(self, a, b, c, d):  # a b c d counter-clockwise seen from the side it faces
        self.triangle(a, b, c)
        self.triangle(a, c, d)

    def piece(self, name, build):
        first = len(self.triangles)
        build()
        self.pieces.append((name, first, len(self.triangles)))

    def signed_volume(self, first=0, end=None):
        v = np.array(self.vertices)
        t = np.array(self.triangles[first:end])
        return float(np.einsum("ij,ij->i", v[t[:, 0]], np.cross(v[t[:, 1]], v[t[:, 2]])).sum() / 6)


def prism(mesh, polygon, base, extrusion):
    """A convex prism, outward: `polygon` (2D, counter-clockwise) in the plane through `base`
    spanned by unit vectors u, v with u x v along `extrusion`; given as (u, v) in `base`."""
    (origin, u, v) = base
    origin, u, v, d = (np.asarray(x, float) for x in (origin, u, v, extrusion))
    low = [origin + px * u + py * v for (px, py) in polygon]
    high = [p + d for p in low]
    n = len(polygon)
    for i in range(1, n - 1):
        mesh.triangle(high[0], high[i], high[i + 1])
        mesh.triangle(low[0], low[i + 1], low[i])
    for i in range(n):
        j = (i + 1) % n
        mesh.quad(low[i], low[j], high[j], high[i])


def box(mesh, lo, hi):
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    prism(mesh, [(x0, y0), (x1, y0), (x1, y1), (x0, y1)],
          ((0, 0, z0), (1, 0, 0), (0, 1, 0)), (0, 0, z1 - z0))


def grid_union(mesh, boxes, holes):
    """The boundary of a union of axis-aligned boxes minus `holes`, on the grid of all their
    coordinates: one closed, outward surface whose faces share the grid's vertices (no
    T-junctions). A cell is solid when its centre is in some box and in no hole."""
    axes = [sorted({b[s][a] for b in boxes + holes for s in (0, 1)}) for a in range(3)]
    shape = tuple(len(g) - 1 for g in axes)
    centres = [0.5 * (np.array(g[1:]) + np.array(g[:-1])) for g in axes]
    cx, cy, cz = np.meshgrid(*centres, indexing="ij")

    def inside(bs):
        m = np.zeros(shape, bool)
        for lo, hi in bs:
            m |= ((cx > lo[0]) & (cx < hi[0]) & (cy > lo[1]) & (cy < hi[1]) &
                  (cz > lo[2]) & (cz < hi[2]))
        return m

    solid = inside(boxes) & ~inside(holes)
    padded = np.zeros(tuple(s + 2 for s in shape), bool)
    padded[1:-1, 1:-1, 1:-1] = solid
    point = lambda i, j, k: (axes[0][i], axes[1][j], axes[2][k])  # noqa: E731
    for i, j, k in zip(*np.nonzero(solid)):
        i, j, k = int(i), int(j), int(k)
        # Each face: the four corners counter-clockwise seen from outside the cell.
        if not padded[i, j + 1, k + 1]:  # -x
            mesh.quad(point(i, j, k), point(i, j, k + 1), point(i, j + 1, k + 1), point(i, j + 1, k))
        if not padded[i + 2, j + 1, k + 1]:  # +x
            mesh.quad(point(i + 1, j, k), point(i + 1, j + 1, k), point(i + 1, j + 1, k + 1),
                      point(i + 1, j, k + 1))
        if not padded[i + 1, j, k + 1]:  # -y
            mesh.quad(point(i, j, k), point(i + 1, j, k), point(i + 1, j, k + 1), point(i, j, k + 1))
        if not padded[i + 1, j + 2, k + 1]:  # +y
            mesh.quad(point(i, j + 1, k), point(i, j + 1, k + 1), point(i + 1, j + 1, k + 1),
                      point(i + 1, j + 1, k))
        if not padded[i + 1, j + 1, k]:  # -z
            mesh.quad(point(i, j, k), point(i, j + 1, k), point(i + 1, j + 1, k), point(i + 1, j, k))
        if not padded[i + 1, j + 1, k + 2]:  # +z
            mesh.quad(point(i, j, k + 1), point(i + 1, j, k + 1), point(i + 1, j + 1, k + 1),
                      point(i, j + 1, k + 1))
    return solid


# ----------------------------------------------------------------------------------------------
# Writers (fixed formats: same bytes every run)


def fmt(x, digits=4):
    return f"{round(float(x), digits) + 0.0:.{digits}f}"


def facet_normal(a, b, c):
    n = np.cross(np.subtract(b, a), np.subtract(c, a))
    return n / np.linalg.norm(n)


def write_text(path, text):
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", encoding="utf-8", newline="\n") as f:
        f.write(text)


def write_stl_binary(path, mesh, header):
    h = header.encode("ascii")
    assert len(h) <= 80 and not h.lower().startswith(b"solid")  # "solid" reads as ASCII STL
    out = [h.ljust(80, b" "), struct.pack("<I", len(mesh.triangles))]
    v32 = np.array(mesh.vertices, np.float32)
    for t in mesh.triangles:
        a, b, c = (v32[i].astype(np.float64) for i in t)
        out.append(struct.pack("<3f", *facet_normal(a, b, c)))
        out.append(v32[list(t)].tobytes())
        out.append(b"\0\0")
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(b"".join(out))


def write_stl_ascii(path, mesh, name):
    lines = [f"solid {name}"]
    for t in mesh.triangles:
        a, b, c = (mesh.vertices[i] for i in t)
        n = facet_normal(a, b, c)
        lines.append("  facet normal " + " ".join(fmt(x, 6) for x in n))
        lines.append("    outer loop")
        for p in (a, b, c):
            lines.append("      vertex " + " ".join(fmt(x) for x in p))
        lines.append("    endloop")
        lines.append("  endfacet")
    lines.append(f"endsolid {name}")
    write_text(path, "\n".join(lines) + "\n")


def write_obj(path, mesh, comment):
    lines = [f"# {line}" for line in comment] + [""]
    lines += ["v " + " ".join(fmt(x) for x in p) for p in mesh.vertices]
    for name, first, end in mesh.pieces:
        lines.append(f"o {name}")
        lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in mesh.triangles[first:end]]
    write_text(path, "\n".join(lines) + "\n")


def write_dae(path, mesh, name, comment):
    positions = " ".join(" ".join(fmt(x) for x in p) for p in mesh.vertices)
    indices = " ".join(f"{a} {b} {c}" for a, b, c in mesh.triangles)
    nv, nt = len(mesh.vertices), len(mesh.triangles)
    text = f"""<?xml version="1.0" encoding="utf-8"?>
<!-- {comment} -->
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset>
    <contributor><authoring_tool>{GENERATOR}</authoring_tool></contributor>
    <!-- created/modified are required by the schema; fixed so the bytes never change -->
    <created>2000-01-01T00:00:00Z</created>
    <modified>2000-01-01T00:00:00Z</modified>
    <unit meter="1" name="meter"/>
    <up_axis>Z_UP</up_axis>
  </asset>
  <library_geometries>
    <geometry id="{name}-mesh" name="{name}">
      <mesh>
        <source id="{name}-positions">
          <float_array id="{name}-positions-array" count="{3 * nv}">{positions}</float_array>
          <technique_common>
            <accessor source="#{name}-positions-array" count="{nv}" stride="3">
              <param name="X" type="float"/>
              <param name="Y" type="float"/>
              <param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="{name}-vertices">
          <input semantic="POSITION" source="#{name}-positions"/>
        </vertices>
        <triangles count="{nt}">
          <input semantic="VERTEX" source="#{name}-vertices" offset="0"/>
          <p>{indices}</p>
        </triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene" name="scene">
      <node id="{name}" name="{name}" type="NODE">
        <instance_geometry url="#{name}-mesh"/>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene>
    <instance_visual_scene url="#scene"/>
  </scene>
</COLLADA>
"""
    write_text(path, text)


def mesh_link(uris, indent):
    """A link's <collision> and <visual> elements, one pair per (name, uri)."""
    pad = " " * indent
    out = []
    for name, uri in uris:
        geometry = (f"<geometry><mesh><uri>{uri}</uri><scale>1 1 1</scale></mesh></geometry>")
        out.append(f"{pad}<collision name=\"{name}\">\n{pad}  {geometry}\n{pad}</collision>")
        out.append(f"{pad}<visual name=\"{name}_visual\">\n{pad}  {geometry}\n{pad}</visual>")
    return "\n".join(out)


CAMERA_MAP_VEHICLE = """vehicle:
  radius: 0.35    # m, collision sphere
  max_speed: 5.0  # m/s
  max_acceleration: 10.0  # m/s^2

camera:           # as paper_maze.yaml (the paper's Table 2)
  width: 640
  height: 480
  hfov_deg: 60
  vfov_deg: 45
  min_range: 0.11
  max_range: 15
  rate_hz: 10
  pixel_stride: 4

map:              # as paper_maze.yaml (the paper's Table 2)
  resolution: 0.5
  prob_hit: 0.65
  prob_miss: 0.35
  max_range: 15
  range_model: euclidean
"""


def num(x):
    """A YAML number: shortest of up to 2 decimals."""
    s = f"{round(float(x), 2) + 0.0:.2f}".rstrip("0").rstrip(".")
    return s if s not in ("", "-0") else "0"


def vec(p):
    return "[" + ", ".join(num(x) for x in p) + "]"


# ----------------------------------------------------------------------------------------------
# World 1: the office

# Inside of the outer walls: x in [0, 30], y in [0, 20], floor top z = 0, ceiling z = 3.5.
OFFICE_X, OFFICE_Y, OFFICE_H = 30.0, 20.0, 3.5
OUTER_T, INNER_T = 0.3, 0.25
DOOR_W, DOOR_H = 2.0, 2.5
CORRIDOR = (8.5, 11.5)  # y range, free
OFFICE_START = (2.0, 10.0, 1.0)  # in the corridor's west end, 1 m above the floor
OFFICE_HOVER_Z = 2.0
OFFICE_GOAL = ((22.625, 11.75, 0.0), (30.0, 20.0, 3.5))  # room N4, reached only through N3


def office_walls():
    """Wall boxes (2D rect, z 0..3.5) and doorway holes (z 0..2.5), as ((lo), (hi)) boxes."""
    t, h = INNER_T, OFFICE_H
    X, Y, T = OFFICE_X, OFFICE_Y, OUTER_T
    ys, yn = CORRIDOR[0] - t, CORRIDOR[1] + t  # south rooms end at ys, north rooms start at yn
    walls = {
        "outer_south": ((-T, -T), (X + T, 0)),
        "outer_north": ((-T, Y), (X + T, Y + T)),
        "outer_west": ((-T, 0), (0, Y)),
        "outer_east": ((X, 0), (X + T, Y)),
        "corridor_south": ((0, ys), (X, CORRIDOR[0])),
        "corridor_north": ((0, CORRIDOR[1]), (X, yn)),
        # South rooms S1 | S2 | S3, north rooms N1 | N2 | N3 | N4.
        "s12": ((10 - t / 2, 0), (10 + t / 2, ys)),
        "s23": ((20 - t / 2, 0), (20 + t / 2, ys)),
        "n12": ((7.5 - t / 2, yn), (7.5 + t / 2, Y)),
        "n23": ((15 - t / 2, yn), (15 + t / 2, Y)),
        "n34": ((22.5 - t / 2, yn), (22.5 + t / 2, Y)),
    }
    # Doorways: (wall, from, to) along the wall's long axis.
    doors = [("corridor_south", 4, 6), ("corridor_south", 14, 16), ("corridor_south", 24, 26),
             ("corridor_north", 3, 5), ("corridor_north", 10, 12), ("corridor_north", 18, 20),
             ("n34", 16, 18)]  # N4 has no corridor door: it opens off N3
    boxes = [((x0, y0, 0.0), (x1, y1, h)) for (x0, y0), (x1, y1) in walls.values()]
    holes = []
    for name, a, b in doors:
        (x0, y0), (x1, y1) = walls[name]
        if x1 - x0 > y1 - y0:
            holes.append(((a, y0, 0.0), (b, y1, DOOR_H)))
        else:
            holes.append(((x0, a, 0.0), (x1, b, DOOR_H)))
    return boxes, holes, doors


def office_furniture():
    """(name, kind, parameters) of every piece in furniture.obj."""
    return [
        # Ramp up to a 1 m platform in room S2 (a trapezoid prism along y).
        ("ramp", "ramp", dict(x0=11.5, x1=15.5, x2=17.5, y0=2.0, y1=4.0, top=1.0)),
        # Octagonal pillar, floor to ceiling, in room N2.
        ("pillar", "pillar", dict(cx=11.25, cy=16.0, r=0.35, h=OFFICE_H)),
        ("desk_s1", "box", ((2.0, 1.0, 0.0), (3.6, 1.8, 0.75))),
        ("desk_s3", "box", ((26.5, 1.0, 0.0), (28.1, 1.8, 0.75))),
        ("desk_n1", "box", ((1.0, 18.0, 0.0), (2.6, 18.8, 0.75))),
        ("desk_n3", "box", ((16.5, 18.5, 0.0), (18.1, 19.3, 0.75))),
        ("desk_n4", "box", ((27.5, 18.0, 0.0), (29.1, 18.8, 0.75))),
        ("cabinet_n4", "box", ((29.4, 13.0, 0.0), (29.8, 15.0, 2.0))),
    ]


def build_office():
    walls = Mesh()
    boxes, holes, doors = office_walls()
    walls.piece("walls", lambda: grid_union(walls, boxes, holes))
    # Slabs overhang the outer walls by 0.2 m: they touch the walls face to face only.
    o = OUTER_T + 0.2
    walls.piece("floor", lambda: box(walls, (-o, -o, -0.3), (OFFICE_X + o, OFFICE_Y + o, 0.0)))
    walls.piece("ceiling", lambda: box(walls, (-o, -o, OFFICE_H),
                                       (OFFICE_X + o, OFFICE_Y + o, OFFICE_H + 0.3)))
    furniture = Mesh()
    for name, kind, p in office_furniture():
        if kind == "box":
            furniture.piece(name, lambda p=p: box(furniture, *p))
        elif kind == "ramp":
            # Profile in the x-z plane, extruded along +y: (u, v) = (z, x), since z x x = y.
            poly = [(0, p["x0"]), (p["top"], p["x1"]), (p["top"], p["x2"]), (0, p["x2"])]
            furniture.piece(name, lambda poly=poly, p=p: prism(
                furniture, poly, ((0, p["y0"], 0), (0, 0, 1), (1, 0, 0)), (0, p["y1"] - p["y0"], 0)))
        elif kind == "pillar":
            poly = [(p["cx"] + p["r"] * math.cos(math.pi * (2 * i + 1) / 8),
                     p["cy"] + p["r"] * math.sin(math.pi * (2 * i + 1) / 8)) for i in range(8)]
            furniture.piece(name, lambda poly=poly, p=p: prism(
                furniture, poly, ((0, 0, 0), (1, 0, 0), (0, 1, 0)), (0, 0, p["h"])))
    for mesh in (walls, furniture):
        for name, first, end in mesh.pieces:
            assert mesh.signed_volume(first, end) > 0, name
    return walls, furniture, doors


def write_office():
    walls, furniture, doors = build_office()
    meshes = OFFICE_MODEL_DIR / "meshes"
    write_stl_binary(meshes / "walls.stl", walls,
                     f"mesh_office walls+slabs, generated by {GENERATOR}")
    write_obj(meshes / "furniture.obj", furniture,
              [f"Generated by {GENERATOR} (do not edit: rerun it).",
               "mesh_office ramp and furniture, metres, z up: closed outward solids, one 'o' each."])
    write_text(OFFICE_MODEL_DIR / "model.config", f"""<?xml version="1.0" ?>
<!-- Generated by {GENERATOR} (do not edit: rerun it). -->
<model>
  <name>{OFFICE_MODEL}</name>
  <version>1.0</version>
  <sdf version="1.7">model.sdf</sdf>
  <description>
    The mesh_office building: walls, floor and ceiling slabs (binary STL) and ramp, pillar
    and desks (OBJ), as meshes referenced by model:// URIs.
  </description>
</model>
""")
    uri = f"model://{OFFICE_MODEL}/meshes"
    write_text(OFFICE_MODEL_DIR / "model.sdf", f"""<?xml version="1.0" ?>
<!-- Generated by {GENERATOR} (do not edit: rerun it).
     The office building of env/worlds/mesh_office/mesh_office.world: one static link, two
     meshes in world coordinates (metres). -->
<sdf version="1.7">
  <model name="{OFFICE_MODEL}">
    <static>true</static>
    <link name="link">
{mesh_link([("walls", uri + "/walls.stl"), ("furniture", uri + "/furniture.obj")], 6)}
    </link>
  </model>
</sdf>
""")
    door_text = "\n       ".join(", ".join(f"{w} {a}-{b}" for w, a, b in doors[i:i + 3])
                                  for i in range(0, len(doors), 3))
    write_text(OFFICE_DIR / "mesh_office.world", f"""<?xml version="1.0" ?>
<!-- Generated by {GENERATOR} (do not edit: rerun it).
     An office floor of our own, all meshes: inside 30 x 20 m (x 0..30, y 0..20), floor top at
     z = 0, ceiling at z = 3.5. A 3 m corridor (y 8.5..11.5) runs the length; three rooms open
     off its south side and three off its north side through 2 m wide, 2.5 m high doorways; the
     north-east room N4 (x 22.6..30) opens only off N3. Walls 0.3 m (outer) and 0.25 m thick.
     Doorways (wall, x or y range):
       {door_text}.
     The building is the model {OFFICE_MODEL} (models/{OFFICE_MODEL}/), included by its
     model:// URI: the scenario's model_paths holds ../worlds/mesh_office/models. -->
<sdf version="1.7">
  <world name="mesh_office">
    <include>
      <uri>model://{OFFICE_MODEL}</uri>
      <name>{OFFICE_MODEL}</name>
      <pose>0 0 0 0 0 0</pose>
    </include>
  </world>
</sdf>
""")
    (gx0, gy0, gz0), (gx1, gy1, gz1) = OFFICE_GOAL
    write_text(SCENARIOS / "mesh_office.yaml", f"""# An office floor of our own, all meshes (not in the paper): 30 x 20 m, 3.5 m high, a corridor
# along x and seven rooms off it behind 2 m doorways, a ramp, a pillar and desks. Walls and slabs
# are a binary STL and the furniture an OBJ, in a Gazebo model folder that the world includes by
# model://. Generated by {GENERATOR} (do not edit: rerun it).
name: mesh_office
world: ../worlds/mesh_office/mesh_office.world
model_paths: [../worlds/mesh_office/models]

# The floor inside the outer walls, floor to ceiling.
map_bounds: {{min: [0, 0, 0], max: [{num(OFFICE_X)}, {num(OFFICE_Y)}, {num(OFFICE_H)}]}}
# Below the 2.5 m doorway lintels and the 3.5 m ceiling, 1 m above the floor.
flight_volume:
  - {{min: [0, 0, 1.0], max: [{num(OFFICE_X)}, {num(OFFICE_Y)}, 3.0]}}
# The north-east room N4, the farthest from the start: its only doorway is in its west wall,
# from room N3 (corridor, N3, N4).
goal_region: {{min: {vec((gx0, gy0, gz0))}, max: {vec((gx1, gy1, gz1))}}}

# The corridor's west end, facing east along it; held 1 m above the floor slab (1 m clear of
# every surface, scripts/make_mesh_worlds.py --check).
start: {{position: {vec(OFFICE_START)}, yaw_deg: 0}}
takeoff_altitude: {num(OFFICE_HOVER_Z)}
time_limit: 300
reference_time: 150

{CAMERA_MAP_VEHICLE}""")
    return walls, furniture


# ----------------------------------------------------------------------------------------------
# World 2: the tunnel

TUNNEL_SIDES = 24
TUNNEL_STEP = 0.5  # m between rings along the centreline
TUNNEL_SEED = 20250601
START_S, GOAL_S = 5.0, 5.0  # m from the west and east caps


def centreline(x):
    """Centre point and unit tangent at parameter x in [0, 60]: an S in x-y, a gentle hump in z."""
    k = 2 * math.pi / 60
    p = np.stack([x, 7.0 * np.sin(k * x), 4.5 + 1.0 * np.sin(0.5 * k * x)], axis=-1)
    d = np.stack([np.ones_like(x), 7.0 * k * np.cos(k * x), 0.5 * k * np.cos(0.5 * k * x)], axis=-1)
    return p, d / np.linalg.norm(d, axis=-1, keepdims=True)


def tunnel_rings():
    """Ring centres, tangents, frames and vertex positions (rings x sides x 3)."""
    dense = np.linspace(0.0, 60.0, 60001)
    pts, _ = centreline(dense)
    arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])
    length = arc[-1]
    n_rings = int(round(length / TUNNEL_STEP)) + 1
    s = np.linspace(0.0, length, n_rings)
    x = np.interp(s, arc, dense)
    centres, tangents = centreline(x)
    side = np.cross([0.0, 0.0, 1.0], tangents)
    side /= np.linalg.norm(side, axis=1, keepdims=True)
    up = np.cross(tangents, side)
    theta = 2 * math.pi * np.arange(TUNNEL_SIDES) / TUNNEL_SIDES
    rng = np.random.default_rng(TUNNEL_SEED)
    # Slow radius change along the tunnel, smooth bumps around and along it, a little roughness.
    base = 3.5 + 0.4 * np.sin(2 * math.pi * s / 23.0 + 0.5) + 0.15 * np.sin(2 * math.pi * s / 9.7 + 1.3)
    bumps = np.zeros((n_rings, TUNNEL_SIDES))
    for m, amp in ((2, 0.15), (3, 0.12), (5, 0.08), (7, 0.05)):  # amplitudes in m
        wavelength = 4.0 + 6.0 * rng.random()
        phase_theta, phase_s = 2 * math.pi * rng.random(), 2 * math.pi * rng.random()
        bumps += amp * np.sin(m * theta[None, :] + phase_theta) * \
            np.sin(2 * math.pi * s[:, None] / wavelength + phase_s)
    rough = 0.04 * (2 * rng.random((n_rings, TUNNEL_SIDES)) - 1)
    radius = base[:, None] + bumps + rough
    ring = (centres[:, None, :] + radius[..., None] *
            (np.cos(theta)[None, :, None] * side[:, None, :] +
             np.sin(theta)[None, :, None] * up[:, None, :]))
    return s, centres, tangents, radius, ring


def build_tunnel():
    s, centres, tangents, radius, ring = tunnel_rings()
    mesh = Mesh()
    n, m = ring.shape[0], TUNNEL_SIDES

    def build():
        # Built outward (rings counter-clockwise about the tangent), then every triangle
        # reversed below: the cave shell's normals point into the tunnel.
        for i in range(n - 1):
            for j in range(m):
                k = (j + 1) % m
                mesh.quad(ring[i, j], ring[i, k], ring[i + 1, k], ring[i + 1, j])
        for j in range(m):
            k = (j + 1) % m
            mesh.triangle(centres[0], ring[0, k], ring[0, j])
            mesh.triangle(centres[-1], ring[-1, j], ring[-1, k])

    mesh.piece("tunnel", build)
    assert mesh.signed_volume() > 0
    mesh.triangles = [(a, c, b) for (a, b, c) in mesh.triangles]
    assert mesh.signed_volume() < 0
    return mesh, s, centres, tangents, radius


def vertical_floor(mesh, x, y, z_from):
    """z of the first surface straight below (x, y, z_from) (Moller-Trumbore, every triangle)."""
    v = np.array(mesh.vertices)
    t = np.array(mesh.triangles)
    return ray_hits(v[t[:, 0]], v[t[:, 1]], v[t[:, 2]], np.array([x, y, z_from]),
                    np.array([0.0, 0.0, -1.0]))


def ray_hits(a, b, c, origin, direction):
    e1, e2 = b - a, c - a
    p = np.cross(direction, e2)
    det = np.einsum("ij,ij->i", e1, p)
    ok = np.abs(det) > 1e-12
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    tv = origin - a
    u = np.einsum("ij,ij->i", tv, p) * inv
    q = np.cross(tv, e1)
    w = (q @ direction) * inv
    dist = np.einsum("ij,ij->i", e2, q) * inv
    hit = ok & (u >= 0) & (w >= 0) & (u + w <= 1) & (dist > 0)
    return origin[2] - float(dist[hit].min())


def write_tunnel():
    mesh, s, centres, tangents, radius = build_tunnel()
    meshes = TUNNEL_DIR / "meshes"
    write_dae(meshes / "tunnel.dae", mesh, "tunnel",
              f"Generated by {GENERATOR} (do not edit: rerun it). mesh_tunnel cave shell: a "
              "closed tube with inward normals (negative signed volume: solid outside, free "
              "inside), metres, z up. Same triangles as tunnel_ascii.stl.")
    write_stl_ascii(meshes / "tunnel_ascii.stl", mesh, "mesh_tunnel")
    length = float(s[-1])
    i_start = int(round(START_S / TUNNEL_STEP))
    i_goal = int(round((length - GOAL_S) / TUNNEL_STEP))
    cs, cg = centres[i_start], centres[i_goal]
    floor = vertical_floor(mesh, cs[0], cs[1], cs[2])
    start = (round(cs[0], 2), round(cs[1], 2), math.ceil((floor + 1.2) * 10) / 10)
    hover = round(float(cs[2]), 1)
    yaw = round(math.degrees(math.atan2(tangents[i_start, 1], tangents[i_start, 0])))
    v = np.array(mesh.vertices)
    lo, hi = v.min(axis=0), v.max(axis=0)
    blo, bhi = np.floor((lo - 0.5) * 2) / 2, np.ceil((hi + 0.5) * 2) / 2  # padded, on 0.5 m
    goal_lo = (cg[0] - 2.0, cg[1] - 2.0, cg[2] - 1.5)
    goal_hi = (cg[0] + 2.0, cg[1] + 2.0, cg[2] + 1.5)
    write_text(TUNNEL_DIR / "mesh_tunnel.world", f"""<?xml version="1.0" ?>
<!-- Generated by {GENERATOR} (do not edit: rerun it).
     A cave tunnel of our own: one closed tube mesh with inward normals (a cave shell: the rock
     is everything outside it, the free space inside). The centreline is an S in x-y
     (y = 7 sin(2 pi x / 60), x 0..60, {length:.1f} m along it), its centre at z 4.5 at both
     ends and 5.5 mid-way; the cross-section 24-sided, radius {radius.min():.1f}..{radius.max():.1f} m, bumpy; capped
     at both ends. Its bounds: {" ".join(fmt(x, 2) for x in lo)} to {" ".join(fmt(x, 2) for x in hi)}.
     The mesh is referenced by a path relative to this file (meshes/tunnel.dae);
     meshes/tunnel_ascii.stl holds the same triangles. -->
<sdf version="1.7">
  <world name="mesh_tunnel">
    <model name="tunnel">
      <static>true</static>
      <link name="link">
{mesh_link([("shell", "meshes/tunnel.dae")], 8)}
      </link>
    </model>
  </world>
</sdf>
""")
    write_text(SCENARIOS / "mesh_tunnel.yaml", f"""# A cave tunnel of our own, one mesh (not in the paper): a {length:.0f} m S-shaped tube, radius
# {radius.min():.1f}..{radius.max():.1f} m with bumpy walls, closed at both ends; a COLLADA cave shell (inward normals:
# solid outside). Generated by {GENERATOR} (do not edit: rerun it).
name: mesh_tunnel
world: ../worlds/mesh_tunnel/mesh_tunnel.world
model_paths: []

# The tunnel's bounding box, padded 0.5 m (rounded out to 0.5 m): the rock around the tube is
# solid, so the flight volume needs no other bound.
map_bounds: {{min: {vec(blo)}, max: {vec(bhi)}}}
flight_volume:
  - {{min: {vec(blo)}, max: {vec(bhi)}}}
# Around the centreline {GOAL_S:.0f} m before the east cap.
goal_region: {{min: {vec(goal_lo)}, max: {vec(goal_hi)}}}

# On the centreline {START_S:.0f} m from the west cap, facing along the tunnel, 1.2 m above the
# floor (at {floor:.2f}); the hover point is the tunnel's centre there. Both are >= 1 m clear of
# every wall (scripts/make_mesh_worlds.py --check).
start: {{position: {vec(start)}, yaw_deg: {yaw}}}
takeoff_altitude: {num(hover)}
time_limit: 200
reference_time: 100

{CAMERA_MAP_VEHICLE}""")
    return mesh


# ----------------------------------------------------------------------------------------------
# Check: reads the written files back, independently of the builders above


def read_stl(path):
    data = path.read_bytes()
    if not data[:5].lower() == b"solid" or len(data) == 84 + 50 * struct.unpack("<I", data[80:84])[0]:
        n = struct.unpack("<I", data[80:84])[0]
        assert len(data) == 84 + 50 * n, f"{path}: binary STL size"
        rec = np.frombuffer(data[84:], dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)),
                                                       ("a", "<u2")]), count=n)
        return rec["v"].reshape(-1, 3).astype(np.float32), [("all", 0, n)]
    nums = re.findall(r"^\s*vertex\s+(\S+)\s+(\S+)\s+(\S+)", data.decode("ascii"), re.M)
    corners = np.array(nums, dtype=np.float64).astype(np.float32)
    return corners, [("all", 0, len(corners) // 3)]


def read_obj(path):
    verts, corners, pieces = [], [], []
    for line in path.read_text().splitlines():
        f = line.split()
        if not f or f[0].startswith("#"):
            continue
        if f[0] == "v":
            verts.append([float(x) for x in f[1:4]])
        elif f[0] == "o":
            pieces.append([f[1], len(corners) // 3, len(corners) // 3])
        elif f[0] == "f":
            assert len(f) == 4, line
            corners += [verts[int(x.split("/")[0]) - 1] for x in f[1:]]
            pieces[-1][2] = len(corners) // 3
    return np.array(corners, np.float64).astype(np.float32), [tuple(p) for p in pieces]


def read_dae(path):
    ns = {"c": "http://www.collada.org/2005/11/COLLADASchema"}
    root = ET.parse(path).getroot()
    assert root.find("c:asset/c:unit", ns).get("meter") == "1"
    assert root.find("c:asset/c:up_axis", ns).text == "Z_UP"
    assert root.find("c:scene/c:instance_visual_scene", ns) is not None
    geometries = root.findall("c:library_geometries/c:geometry", ns)
    assert len(geometries) == 1
    mesh = geometries[0].find("c:mesh", ns)
    array = mesh.find("c:source/c:float_array", ns)
    pos = np.array(array.text.split(), np.float64).astype(np.float32)
    assert pos.size == int(array.get("count"))
    tri = mesh.find("c:triangles", ns)
    idx = np.array(tri.find("c:p", ns).text.split(), np.int64)
    assert idx.size == 3 * int(tri.get("count"))
    url = root.find("c:library_visual_scenes/c:visual_scene/c:node/c:instance_geometry", ns).get("url")
    assert url == "#" + geometries[0].get("id")
    return pos.reshape(-1, 3)[idx], [("all", 0, idx.size // 3)]


class Checked:
    """A mesh from its triangle corners, with identical (float32) corners joined."""

    def __init__(self, corners, pieces):
        keys, inverse = np.unique(corners.view(np.dtype((np.void, 12))).ravel(), return_inverse=True)
        self.v = corners.astype(np.float64)[np.unique(inverse, return_index=True)[1]]
        self.t = inverse.reshape(-1, 3)
        self.pieces = pieces
        self.tri = self.v[self.t]

    def problems(self):
        out = []
        t = self.t
        if np.any((t[:, 0] == t[:, 1]) | (t[:, 1] == t[:, 2]) | (t[:, 0] == t[:, 2])):
            out.append("a triangle repeats a vertex")
        a, b, c = self.tri[:, 0], self.tri[:, 1], self.tri[:, 2]
        area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
        if area.min() < 1e-6:
            out.append(f"degenerate triangle (area {area.min():.3g} m^2)")
        directed = np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]])
        uniq, counts = np.unique(directed, axis=0, return_counts=True)
        if counts.max() > 1:
            out.append(f"{int((counts > 1).sum())} directed edges used twice (orientation or non-manifold)")
        forward = {tuple(e) for e in uniq.tolist()}
        missing = sum(1 for (p, q) in forward if (q, p) not in forward)
        if missing:
            out.append(f"{missing} edges without an opposite twin (open or inconsistent)")
        return out

    def volume(self, first=0, end=None):
        tri = self.tri[first:end]
        return float(np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2])).sum() / 6)

    def components(self):
        parent = list(range(len(self.v)))

        def root(i):
            while parent[i] != i:
                parent[i] = parent[parent[i]]
                i = parent[i]
            return i

        for a, b, c in self.t.tolist():
            for p, q in ((a, b), (b, c)):
                rp, rq = root(p), root(q)
                if rp != rq:
                    parent[max(rp, rq)] = min(rp, rq)
        labels = np.array([root(int(a)) for a in self.t[:, 0]])
        return [np.nonzero(labels == r)[0] for r in sorted(set(labels.tolist()))]

    def winding(self, p):
        """Generalised winding number at p (+1 inside an outward closed surface)."""
        a, b, c = (self.tri[:, k] - p for k in range(3))
        la, lb, lc = (np.linalg.norm(x, axis=1) for x in (a, b, c))
        num = np.einsum("ij,ij->i", a, np.cross(b, c))
        den = (la * lb * lc + np.einsum("ij,ij->i", a, b) * lc + np.einsum("ij,ij->i", b, c) * la +
               np.einsum("ij,ij->i", c, a) * lb)
        return float(2 * np.arctan2(num, den).sum() / (4 * math.pi))

    def distance(self, points, tri=None):
        """Distance from each point to the nearest triangle (Ericson's closest point)."""
        tri = self.tri if tri is None else tri
        points = np.atleast_2d(points)
        return np.array([point_triangles(p, tri).min() for p in points])


def point_triangles(p, tri):
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    ab, ac, ap = b - a, c - a, p - a
    d1, d2 = np.einsum("ij,ij->i", ab, ap), np.einsum("ij,ij->i", ac, ap)
    bp = p - b
    d3, d4 = np.einsum("ij,ij->i", ab, bp), np.einsum("ij,ij->i", ac, bp)
    cp = p - c
    d5, d6 = np.einsum("ij,ij->i", ab, cp), np.einsum("ij,ij->i", ac, cp)
    va, vb, vc = d3 * d6 - d5 * d4, d5 * d2 - d1 * d6, d1 * d4 - d3 * d2
    with np.errstate(divide="ignore", invalid="ignore"):
        denom = 1.0 / (va + vb + vc)
        v, w = vb * denom, vc * denom
        closest = a + ab * v[:, None] + ac * w[:, None]  # interior
        t_ab = d1 / (d1 - d3)
        t_ac = d2 / (d2 - d6)
        t_bc = (d4 - d3) / ((d4 - d3) + (d5 - d6))
    cases = [
        ((d1 <= 0) & (d2 <= 0), a),
        ((d3 >= 0) & (d4 <= d3), b),
        ((d6 >= 0) & (d5 <= d6), c),
        ((vc <= 0) & (d1 >= 0) & (d3 <= 0), a + ab * t_ab[:, None]),
        ((vb <= 0) & (d2 >= 0) & (d6 <= 0), a + ac * t_ac[:, None]),
        ((va <= 0) & ((d4 - d3) >= 0) & ((d5 - d6) >= 0), b + (c - b) * t_bc[:, None]),
    ]
    done = np.zeros(len(tri), bool)
    result = closest.copy()
    for cond, q in cases:
        take = cond & ~done
        result[take] = q[take]
        done |= take
    return np.linalg.norm(result - p, axis=1)


def scenario_values(path):
    text = path.read_text()
    numbers = lambda s: [float(x) for x in re.findall(r"-?\d+(?:\.\d+)?", s)]  # noqa: E731
    line = lambda key: re.search(rf"^\s*{key}:(.*)$", text, re.M).group(1)  # noqa: E731
    start = numbers(re.search(r"position: \[([^\]]*)\]", line("start")).group(1))
    goal = numbers(line("goal_region"))
    fv = numbers(re.search(r"^flight_volume:\n\s*- (.*)$", text, re.M).group(1))
    return dict(
        world=line("world").strip(),
        model_paths=re.findall(r"[^\[\], ]+", line("model_paths")),
        start=np.array(start), hover=float(line("takeoff_altitude").split()[0]),
        goal=(np.array(goal[:3]), np.array(goal[3:])),
        flight=(np.array(fv[:3]), np.array(fv[3:])),
        bounds=(np.array(numbers(line("map_bounds"))[:3]), np.array(numbers(line("map_bounds"))[3:])),
        radius=float(re.search(r"^\s*radius:\s*(\S+)", text, re.M).group(1)))


def world_meshes(scenario_file, values):
    """(uri, file) of every collision mesh the world names, resolved as the loader will."""
    world = (scenario_file.parent / values["world"]).resolve()
    dirs = [(scenario_file.parent / d).resolve() for d in values["model_paths"]]

    def model(uri):
        rest = uri[len("model://"):]
        for d in dirs:
            if (d / rest.split("/")[0]).is_dir():
                return d / rest
        raise AssertionError(f"{uri}: in no model path")

    out = []

    def walk(sdf_file):
        root = ET.parse(sdf_file).getroot()
        assert root.tag == "sdf" and root.get("version") == "1.7", sdf_file
        for m in root.iter("model"):
            assert m.findtext("static") == "true", f"{sdf_file}: model {m.get('name')} not static"
        for inc in root.iter("include"):
            folder = model(inc.findtext("uri"))
            config = ET.parse(folder / "model.config").getroot()
            walk(folder / config.find("sdf").text.strip())
        for col in root.iter("collision"):
            uri = col.findtext("geometry/mesh/uri")
            assert col.findtext("geometry/mesh/scale") == "1 1 1"
            f = model(uri) if uri.startswith("model://") else sdf_file.parent / uri
            assert f.is_file(), f"{sdf_file}: {uri} -> {f} missing"
            out.append((uri, f))

    walk(world)
    return out


READERS = {".stl": read_stl, ".obj": read_obj, ".dae": read_dae}


def check_mesh(label, path, want_sign, failures):
    corners, pieces = READERS[path.suffix](path)
    m = Checked(corners, pieces)
    issues = m.problems()
    comps = m.components()
    signs = [float(np.einsum("ij,ij->i", m.tri[c, 0], np.cross(m.tri[c, 1], m.tri[c, 2])).sum() / 6)
             for c in comps]
    if any(math.copysign(1, s) != want_sign for s in signs):
        issues.append(f"component volumes {signs}: expected sign {want_sign:+d}")
    lo, hi = m.v.min(axis=0), m.v.max(axis=0)
    print(f"  {label}: {len(m.t)} triangles, {len(m.v)} vertices, {len(comps)} closed piece(s), "
          f"signed volume {m.volume():.2f} m^3, bounds {np.round(lo, 3).tolist()} .. {np.round(hi, 3).tolist()}")
    for issue in issues:
        failures.append(f"{label}: {issue}")
    return m


def check_point(label, m_list, p, inside_wanted, failures):
    """inside_wanted: True = inside the (cave) free space of m_list[0]; False = outside all."""
    p = np.asarray(p, float)
    clearance = min(float(m.distance(p)[0]) for m in m_list)
    windings = [m.winding(p) for m in m_list]
    if inside_wanted:
        ok_side = abs(windings[0] + 1) < 1e-6  # inside a negatively oriented shell
    else:
        ok_side = all(abs(w) < 1e-6 for w in windings)
    print(f"    {label} {np.round(p, 3).tolist()}: clearance {clearance:.2f} m, "
          f"winding {[round(w, 3) for w in windings]}")
    if not ok_side:
        failures.append(f"{label}: not in the free space (winding {windings})")
    if clearance < CLEARANCE - 1e-9:
        failures.append(f"{label}: clearance {clearance:.3f} m < {CLEARANCE} m")


def flood_reaches_goal(meshes, values, cell=0.5):
    """Flood of the flight volume's cells whose centres are >= radius from every triangle."""
    lo, hi = values["flight"]
    n = np.floor((hi - lo) / cell + 1e-9).astype(int)
    axes = [lo[a] + cell * (np.arange(n[a]) + 0.5) for a in range(3)]
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    tri = np.concatenate([m.tri for m in meshes])
    tlo, thi = tri.min(axis=1), tri.max(axis=1)
    r = values["radius"]
    free = np.ones(len(grid), bool)
    for chunk in range(0, len(grid), 256):
        g = grid[chunk:chunk + 256]
        gap = np.maximum(0, np.maximum(tlo[None] - g[:, None], g[:, None] - thi[None]))
        near = np.linalg.norm(gap, axis=2) < r
        for row in np.nonzero(near.any(axis=1))[0]:
            if point_triangles(g[row], tri[near[row]]).min() < r:
                free[chunk + row] = False
    free = free.reshape(tuple(n))
    seed = tuple(np.floor((np.array([*values["start"][:2], values["hover"]]) - lo) / cell).astype(int))
    reached = np.zeros_like(free)
    stack = [seed] if free[seed] else []
    while stack:
        i = stack.pop()
        if reached[i]:
            continue
        reached[i] = True
        for a in range(3):
            for s in (-1, 1):
                j = list(i)
                j[a] += s
                j = tuple(j)
                if all(0 <= j[k] < n[k] for k in range(3)) and free[j] and not reached[j]:
                    stack.append(j)
    glo, ghi = values["goal"]
    centres = grid.reshape(*n, 3)
    in_goal = np.all((centres >= glo) & (centres <= ghi), axis=-1)
    return int(reached.sum()), int((reached & in_goal).sum())


def check():
    failures = []
    # Office.
    path = SCENARIOS / "mesh_office.yaml"
    values = scenario_values(path)
    print(f"mesh_office ({path.relative_to(ROOT)}):")
    meshes = []
    for uri, f in world_meshes(path, values):
        print(f"  uri {uri}")
        meshes.append(check_mesh(f.relative_to(ROOT).as_posix(), f, +1, failures))
    start = values["start"]
    hover = np.array([start[0], start[1], values["hover"]])
    check_point("start", meshes, start, False, failures)
    check_point("hover", meshes, hover, False, failures)
    reached, in_goal = flood_reaches_goal(meshes, values)
    print(f"    flood (0.5 m cells, {values['radius']} m sphere): {reached} cells reached, "
          f"{in_goal} in the goal region")
    if in_goal == 0:
        failures.append("mesh_office: the goal region is not reachable from the hover point")
    # Tunnel.
    path = SCENARIOS / "mesh_tunnel.yaml"
    values = scenario_values(path)
    print(f"mesh_tunnel ({path.relative_to(ROOT)}):")
    (uri, f), = world_meshes(path, values)
    print(f"  uri {uri}")
    dae = check_mesh(f.relative_to(ROOT).as_posix(), f, -1, failures)
    stl_path = f.parent / "tunnel_ascii.stl"
    stl = check_mesh(stl_path.relative_to(ROOT).as_posix(), stl_path, -1, failures)
    if not (dae.tri.shape == stl.tri.shape and np.array_equal(dae.tri, stl.tri)):
        failures.append("tunnel.dae and tunnel_ascii.stl differ")
    else:
        print("  tunnel.dae and tunnel_ascii.stl: the same triangles, in the same order")
    start = values["start"]
    hover = np.array([start[0], start[1], values["hover"]])
    check_point("start", [dae], start, True, failures)
    check_point("hover", [dae], hover, True, failures)
    climb = [start + (hover - start) * k / 10 for k in range(1, 10)]
    clear = dae.distance(np.array(climb)).min()
    print(f"    climb start -> hover: clearance >= {clear:.2f} m")
    if clear < CLEARANCE:
        failures.append(f"mesh_tunnel: climb clearance {clear:.2f} m")
    s, centres, tangents, radius, ring = tunnel_rings()
    # The tube must not fold: every ring ahead of the previous ring's plane.
    ahead = np.einsum("ijk,ik->ij", ring[1:] - centres[:-1, None, :], tangents[:-1])
    if ahead.min() <= 0:
        failures.append("mesh_tunnel: rings fold over")
    # From the start's ring to the goal's: a free tube around the centreline joins them.
    path = centres[(s >= START_S - 1e-9) & (s <= s[-1] - GOAL_S + 1e-9)]
    along = dae.distance(path)
    print(f"    centreline start -> goal ({len(path)} ring centres 0.5 m apart of {len(centres)}, "
          f"{s[-1]:.1f} m in all): clearance {along.min():.2f} .. {along.max():.2f} m; "
          f"rings >= {ahead.min():.2f} m apart")
    if along.min() < values["radius"] + 1.0:
        failures.append("mesh_tunnel: the centreline passes within radius + 1 m of a wall")
    glo, ghi = values["goal"]
    in_goal = np.all((centres >= glo) & (centres <= ghi), axis=1)
    print(f"    goal region holds {int(in_goal.sum())} ring centres")
    if not in_goal.any():
        failures.append("mesh_tunnel: no centreline point in the goal region")
    flo, fhi = values["flight"]
    if np.any(dae.v.min(axis=0) < flo) or np.any(dae.v.max(axis=0) > fhi):
        failures.append("mesh_tunnel: the tube is not inside the flight volume")
    for name, p in (("start", start), ("hover", hover)):
        if not (np.all(p >= flo) and np.all(p <= fhi)):
            failures.append(f"mesh_tunnel: {name} outside the flight volume")
    if failures:
        print("FAILED:\n  " + "\n  ".join(failures))
        return 1
    print("all checks passed")
    return 0


def main(argv):
    if argv[1:] == ["--check"]:
        return check()
    if argv[1:]:
        print(__doc__)
        return 2
    walls, furniture = write_office()
    tunnel = write_tunnel()
    print(f"mesh_office: walls.stl {len(walls.triangles)} triangles, furniture.obj "
          f"{len(furniture.triangles)} triangles; mesh_tunnel: {len(tunnel.triangles)} triangles")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
