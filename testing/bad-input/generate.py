#!/usr/bin/env python3
"""Writes the bad-input corpus (testing/bad-input/) from first principles, independent of the C++
writer, so that the corpus does not inherit the writer's mistakes. Run it again after changing
the list; the files are checked in so that a test run does not depend on this script.

bin/*.bin          each must be rejected by `isr info` (header, layout and index checks)
scene/*.isr        each must be rejected by `isr info` and `isr verify` (JSON and scene model)
verify/*/scene.isr valid scene files whose data is bad; `isr verify` must reject them
"""
import math
import os
import shutil
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
MAGIC = b"ISR-BIN\n"


def crc32c(data, crc=0):
    crc ^= 0xFFFFFFFF
    for byte in data:
        crc ^= byte
        for _ in range(8):
            crc = (crc >> 1) ^ (0x82F63B78 if crc & 1 else 0)
    return crc ^ 0xFFFFFFFF


def align64(x):
    return (x + 63) // 64 * 64


def header(kind, vertices, triangles, bounds, value_range, name, arrays, checksum_ok=True,
           magic=MAGIC, version=1):
    h = bytearray(256)
    h[0:8] = magic
    struct.pack_into("<IIQQ", h, 8, version, kind, vertices, triangles)
    struct.pack_into("<6d", h, 32, *bounds)
    struct.pack_into("<2d", h, 80, *value_range)
    h[96:96 + len(name)] = name
    for slot, (offset, size) in enumerate(arrays):
        struct.pack_into("<QQ", h, 160 + 16 * slot, offset, size)
    crc = crc32c(bytes(h[:252]))
    struct.pack_into("<I", h, 252, crc if checksum_ok else crc ^ 1)
    return h


def layout(sizes):
    """The writer's layout: each present array at the next 64-byte boundary."""
    arrays, end = [], 256
    for size in sizes:
        if size == 0:
            arrays.append((0, 0))
        else:
            offset = align64(end)
            arrays.append((offset, size))
            end = offset + size
    return arrays, end


def tetrahedron(nan_position=False, bad_index=False):
    positions = [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]
    if nan_position:
        positions[4] = math.nan
    indices = [0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3]
    if bad_index:
        indices[7] = 4  # one past the last vertex
    normals = [-1, -1, -1, 1, 0, 0, 0, 1, 0, 0, 0, 1]
    return (struct.pack("<12I", *indices), struct.pack("<12f", *positions),
            struct.pack("<12f", *normals))


def mesh(**kw):
    """A valid tetrahedron mesh file; keyword arguments break one thing each."""
    idx, pos, nrm = tetrahedron(kw.pop("nan_position", False), kw.pop("bad_index", False))
    arrays, end = layout([len(idx), len(pos), len(nrm), 0])
    arrays = kw.pop("arrays", arrays)
    body = bytearray(end)
    for (offset, size), data in zip(arrays[:3], (idx, pos, nrm)):
        if size and offset + len(data) <= end:
            body[offset:offset + len(data)] = data
    h = header(1, kw.pop("vertices", 4), kw.pop("triangles", 4),
               kw.pop("bounds", (0, 1, 0, 1, 0, 1)), (0, 0), b"", arrays,
               checksum_ok=kw.pop("checksum_ok", True), magic=kw.pop("magic", MAGIC),
               version=kw.pop("version", 1))
    if kw.pop("kind", None) is not None:
        raise ValueError("use raw headers for kinds")
    assert not kw, kw
    body[0:256] = h
    return bytes(body)


def attribute(values, name=b"wss", value_range=None, vertices=None, size=None):
    data = struct.pack("<%df" % len(values), *values)
    arrays, end = layout([0, 0, 0, len(data)])
    if size is not None:
        arrays[3] = (arrays[3][0], size)
    finite = [v for v in values if not math.isnan(v)]
    value_range = value_range or (min(finite), max(finite))
    h = header(2, len(values) if vertices is None else vertices, 0, (0,) * 6, value_range, name,
               arrays)
    return bytes(h) + data


def agents(radii=(0.5, 0.25, 1.0), centers=(0, 0, 0, 1, 0, 0, 0, 2, 0), version=2, triangles=0,
           radius_range=None):
    """A valid agents file (version 2, kind 3: centres and radii); keyword arguments break one
    thing each."""
    pos = struct.pack("<%df" % len(centers), *centers)
    rad = struct.pack("<%df" % len(radii), *radii)
    arrays, end = layout([0, len(pos), 0, len(rad)])
    body = bytearray(end)
    body[arrays[1][0]:arrays[1][0] + len(pos)] = pos
    body[arrays[3][0]:arrays[3][0] + len(rad)] = rad
    xs, ys, zs = centers[0::3], centers[1::3], centers[2::3]
    bounds = (min(xs), max(xs), min(ys), max(ys), min(zs), max(zs))
    finite = [r for r in radii if not math.isnan(r)]
    h = header(3, len(radii), triangles, bounds, radius_range or (min(finite), max(finite)), b"",
               arrays, version=version)
    body[0:256] = h
    return bytes(body)


def write(path, data):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data)


def bin_cases():
    good = mesh()
    arrays, end = layout([48, 48, 48, 0])
    huge = (1 << 62) + 1
    h = bytearray(good[:256])
    struct.pack_into("<I", h, 12, 7)
    struct.pack_into("<I", h, 252, crc32c(bytes(h[:252])))
    bad_kind = bytes(h) + good[256:]
    return {
        "empty.bin": b"",
        "truncated-header.bin": good[:100],
        "truncated-indices.bin": good[:arrays[0][0] + 20],
        "truncated-positions.bin": good[:arrays[1][0] + 20],
        "truncated-normals.bin": good[:arrays[2][0] + 20],
        "trailing-bytes.bin": good + b"\0" * 64,
        "wrong-magic.bin": mesh(magic=b"ISR-BIX\n"),
        "wrong-version.bin": mesh(version=3),
        "agents-in-version-1.bin": agents(version=1),
        "agents-zero-radius.bin": agents(radii=(0.5, 0.0, 1.0), radius_range=(0.5, 1.0)),
        "agents-nan-radius.bin": agents(radii=(0.5, math.nan, 1.0)),
        "agents-with-triangles.bin": agents(triangles=1),
        "agents-negative-radius-range.bin": agents(radius_range=(-1.0, 1.0)),
        "unknown-kind.bin": bad_kind,
        "header-checksum.bin": mesh(checksum_ok=False),
        "vertex-count-overflow.bin": mesh(vertices=huge),
        "triangle-count-overflow.bin": mesh(triangles=huge),
        "offset-past-end.bin": mesh(arrays=[arrays[0], (1 << 40, 48), arrays[2], (0, 0)]),
        "offset-wraps-around.bin": mesh(arrays=[arrays[0], ((1 << 64) - 64, 48), arrays[2],
                                                (0, 0)]),
        "misaligned-offset.bin": mesh(arrays=[arrays[0], (arrays[1][0] + 4, 48), arrays[2],
                                              (0, 0)]),
        "overlapping-arrays.bin": mesh(arrays=[arrays[0], arrays[0], arrays[2], (0, 0)]),
        "size-mismatch.bin": mesh(arrays=[arrays[0], (arrays[1][0], 44), arrays[2], (0, 0)]),
        "index-out-of-range.bin": mesh(bad_index=True),
        "nan-bounds.bin": mesh(bounds=(0, math.nan, 0, 1, 0, 1)),
        "inf-bounds.bin": mesh(bounds=(0, 1, -math.inf, 1, 0, 1)),
        "unordered-bounds.bin": mesh(bounds=(1, 0, 0, 1, 0, 1)),
        "attribute-empty-name.bin": attribute([1, 2, 3, 4], name=b""),
        "attribute-name-no-nul.bin": attribute([1, 2, 3, 4], name=b"n" * 64),
        "attribute-length-mismatch.bin": attribute([1, 2, 3, 4], size=12),
        "attribute-nan-range.bin": attribute([1, 2, 3, 4], value_range=(math.nan, 4)),
    }


def scene_json(mesh_pattern='{variant}/{element}/{element}_{timestep:04}.bin', attributes=""):
    return ('{"format": "isr-scene", "version": 1, "variants": ["full"], "elements": ["lumen"],\n'
            ' "timesteps": [{"index": 0, "time": 0}],\n'
            ' "attributes": [%s],\n'
            ' "files": {"mesh": "%s"}}\n' % (attributes, mesh_pattern))


def scene_cases():
    good = scene_json()
    return {
        "truncated.isr": good[:len(good) // 2],
        "not-json.isr": "ISR-BIN\n",
        "deep-nesting.isr": "[" * 100000 + "]" * 100000,
        "huge-number.isr": good.replace('"time": 0', '"time": 1e400'),
        "huge-index.isr": good.replace('"index": 0', '"index": 1e30'),
        "negative-index.isr": good.replace('"index": 0', '"index": -1'),
        "duplicate-key.isr": good.replace('"version": 1,', '"version": 1, "version": 1,'),
        "invalid-utf8.isr": good.replace("lumen", "lu\udcffmen", 1).encode("utf-8",
                                                                           "surrogateescape"),
        "path-traversal.isr": scene_json("../../../etc/{element}_{timestep}.bin"),
        "absolute-path.isr": scene_json("/etc/{element}_{timestep}.bin"),
        "unknown-placeholder.isr": scene_json("{variant}/{elements}_{timestep}.bin"),
        "wrong-format.isr": good.replace("isr-scene", "isr-scenery"),
        "no-timesteps.isr": good.replace('{"index": 0, "time": 0}', ""),
        "unknown-element-in-attribute.isr": scene_json(
            attributes='{"name": "wss", "elements": ["stent"]}'),
    }


def verify_cases():
    """Folders with a valid scene.isr and bad data."""
    mesh_path = "full/lumen/lumen_0000.bin"
    wss_path = "full/lumen/lumen_0000.wss.bin"
    with_wss = scene_json(attributes='{"name": "wss", "elements": ["lumen"]}')
    return {
        "missing-mesh": {"scene.isr": scene_json()},
        "missing-attribute": {"scene.isr": with_wss, mesh_path: mesh()},
        "nan-position": {"scene.isr": scene_json(), mesh_path: mesh(nan_position=True)},
        "attribute-length-mismatch": {"scene.isr": with_wss, mesh_path: mesh(),
                                      wss_path: attribute([1, 2, 3])},
        "attribute-nan-value": {"scene.isr": with_wss, mesh_path: mesh(),
                                wss_path: attribute([1, math.nan, 3, 4], value_range=(1, 4))},
        "attribute-wrong-name": {"scene.isr": with_wss, mesh_path: mesh(),
                                 wss_path: attribute([1, 2, 3, 4], name=b"pressure")},
        "bad-index-in-scene": {"scene.isr": scene_json(), mesh_path: mesh(bad_index=True)},
    }


def main():
    for folder in ("bin", "scene", "verify"):
        shutil.rmtree(os.path.join(HERE, folder), ignore_errors=True)
    for name, data in bin_cases().items():
        write(os.path.join(HERE, "bin", name), data)
    for name, text in scene_cases().items():
        write(os.path.join(HERE, "scene", name), text if isinstance(text, bytes) else text.encode())
    for case, files in verify_cases().items():
        for name, data in files.items():
            write(os.path.join(HERE, "verify", case, name),
                  data if isinstance(data, bytes) else data.encode())
    # Controls: the same generator's valid files, which the test requires to be accepted.
    write(os.path.join(HERE, "good", "tetrahedron.bin"), mesh())
    write(os.path.join(HERE, "good", "tetrahedron.wss.bin"), attribute([1, 2, 3, 4]))
    write(os.path.join(HERE, "good", "agents.bin"), agents())
    good_scene = os.path.join(HERE, "good", "scene")
    shutil.rmtree(good_scene, ignore_errors=True)
    write(os.path.join(good_scene, "scene.isr"),
          scene_json(attributes='{"name": "wss", "elements": ["lumen"]}').encode())
    write(os.path.join(good_scene, "full/lumen/lumen_0000.bin"), mesh())
    write(os.path.join(good_scene, "full/lumen/lumen_0000.wss.bin"), attribute([1, 2, 3, 4]))


if __name__ == "__main__":
    main()
