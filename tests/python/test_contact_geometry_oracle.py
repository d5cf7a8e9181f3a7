"""The contact geometry's narrow phase against coal's distance query, for random poses of every
pair type.

The C++ side runs in tests/probe/vh_contact_geometry_probe (its header comment gives the file
layout). Separated pairs: the distance, the normal and both witness points (candidate 0) must
agree with coal's; penetrating pairs: the depth and normal against coal's EPA, where the
penetration is a single face's (sphere, capsule, box against a plane; sphere and capsule against
a box whose face gives the least travel).
"""
import subprocess

import numpy as np
import pytest

coal = pytest.importorskip("coal")

PAIRS = ["sphere-plane", "capsule-plane", "box-plane", "sphere-box", "capsule-box", "box-box"]
POSES = 400  # per pair type
# Separated pairs: coal's analytic pairs (sphere/capsule/box against a halfspace, sphere-box)
# agree to rounding; capsule-box and box-box go through coal's GJK, whose result is accurate to
# its convergence criterion (set tight below).
SEPARATED_TOLERANCE = {
    "sphere-plane": 1e-12,
    "capsule-plane": 1e-12,
    "box-plane": 1e-12,
    "sphere-box": 1e-12,
    "capsule-box": 1e-9,
    "box-box": 1e-9,
}
# Penetrating pairs (capsule-box: only those whose segment stays outside the box) against
# coal's EPA or its analytic pairs.
PENETRATING_TOLERANCE = dict(SEPARATED_TOLERANCE)


def random_rotation(rng):
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q = q @ np.diag(np.sign(np.diag(r)))
    if np.linalg.det(q) < 0:
        q[:, 0] = -q[:, 0]
    return q


def rotation_to_z(direction):
    """A rotation whose third column is the unit direction."""
    z = direction / np.linalg.norm(direction)
    helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


def random_shape(kind, rng, center):
    if kind == "sphere":
        return {"center": center, "radius": rng.uniform(0.02, 0.2)}
    if kind == "capsule":
        half = rng.uniform(0.05, 0.3) * random_rotation(rng)[:, 0]
        return {"a": center - half, "b": center + half, "radius": rng.uniform(0.02, 0.15)}
    if kind == "box":
        return {"rotation": random_rotation(rng), "center": center,
                "half": rng.uniform(0.03, 0.3, size=3)}
    normal = random_rotation(rng)[:, 2]
    return {"normal": normal, "offset": float(normal @ center)}


def encode(kind, shape):
    record = np.zeros(15)
    if kind == "sphere":
        record[:4] = [*shape["center"], shape["radius"]]
    elif kind == "capsule":
        record[:7] = [*shape["a"], *shape["b"], shape["radius"]]
    elif kind == "box":
        record[:9] = shape["rotation"].ravel()
        record[9:12] = shape["center"]
        record[12:15] = shape["half"]
    else:
        record[:4] = [*shape["normal"], shape["offset"]]
    return record


def coal_object(kind, shape):
    if kind == "sphere":
        return coal.Sphere(shape["radius"]), coal.Transform3s(np.eye(3), shape["center"])
    if kind == "capsule":
        axis = shape["b"] - shape["a"]
        return (coal.Capsule(shape["radius"], np.linalg.norm(axis)),
                coal.Transform3s(rotation_to_z(axis), 0.5 * (shape["a"] + shape["b"])))
    if kind == "box":
        return coal.Box(*(2.0 * shape["half"])), coal.Transform3s(shape["rotation"], shape["center"])
    return coal.Halfspace(shape["normal"], shape["offset"]), coal.Transform3s()


def coal_distance(body, surface):
    request = coal.DistanceRequest()
    request.enable_signed_distance = True
    request.gjk_tolerance = 1e-15
    request.epa_tolerance = 1e-15
    request.gjk_max_iterations = 1000
    request.epa_max_iterations = 1000
    request.rel_err = 0.0
    request.abs_err = 0.0
    result = coal.DistanceResult()
    coal.distance(*body, *surface, request, result)
    # coal's normal points from the first object (the body) to the second.
    return (result.min_distance, -np.array(result.normal), np.array(result.getNearestPoint1()),
            np.array(result.getNearestPoint2()))


def pair_poses(pair, rng):
    body_kind, surface_kind = pair.split("-")
    poses = []
    for _ in range(POSES):
        surface = random_shape(surface_kind, rng, rng.uniform(-0.2, 0.2, size=3))
        body = random_shape(body_kind, rng, rng.uniform(-0.6, 0.6, size=3))
        poses.append((body_kind, body, surface_kind, surface))
    return poses


@pytest.fixture(scope="module")
def results(build_dir, tmp_path_factory):
    probe = build_dir / "tests" / "probe" / "vh_contact_geometry_probe"
    if not probe.is_file():
        pytest.fail(f"{probe} does not exist: cmake --build {build_dir} --target "
                    "vh_contact_geometry_probe")
    rng = np.random.default_rng(20260514)
    cases = [(pair, pose) for pair in PAIRS for pose in pair_poses(pair, rng)]
    work = tmp_path_factory.mktemp("geometry_probe")
    records = [np.concatenate([[PAIRS.index(pair)], encode(p[0], p[1]), encode(p[2], p[3])])
               for pair, p in cases]
    np.asarray(records, dtype="<f8").tofile(work / "in.bin")
    subprocess.run([str(probe), str(work / "in.bin"), str(work / "out.bin")], check=True)
    out = np.fromfile(work / "out.bin", dtype="<f8").reshape(len(cases), 41)
    return cases, out


def agreement(results, pair):
    """Largest differences to coal over the pair's separated and penetrating poses."""
    cases, out = results
    separated = {"distance": 0.0, "normal": 0.0, "points": 0.0, "count": 0}
    penetrating = {"distance": 0.0, "normal": 0.0, "count": 0}
    # A capsule whose segment enters the box: its face-normal travel is no less than the least
    # travel coal's EPA finds (which may be along an edge direction); only counted.
    segment_inside = {"count": 0, "extra_depth_min": 0.0, "extra_depth_max": 0.0}
    for (name, (bk, body, sk, surface)), row in zip(cases, out):
        if name != pair:
            continue
        assert row[0] >= 1, f"{pair}: no candidate"
        d, n, p_body, p_surface = row[1], row[2:5], row[5:8], row[8:11]
        np.testing.assert_allclose(p_body, p_surface + d * n, atol=1e-12)
        cd, cn, cp_body, cp_surface = coal_distance(coal_object(bk, body), coal_object(sk, surface))
        if d > 0.0:
            separated["count"] += 1
            separated["distance"] = max(separated["distance"], abs(d - cd))
            separated["normal"] = max(separated["normal"], np.linalg.norm(n - cn))
            separated["points"] = max(separated["points"], np.linalg.norm(p_body - cp_body),
                                      np.linalg.norm(p_surface - cp_surface))
        elif bk == "capsule" and sk == "box" and cd + body["radius"] <= 0.0:
            segment_inside["count"] += 1
            segment_inside["extra_depth_min"] = min(segment_inside["extra_depth_min"], cd - d)
            segment_inside["extra_depth_max"] = max(segment_inside["extra_depth_max"], cd - d)
        else:
            penetrating["count"] += 1
            penetrating["distance"] = max(penetrating["distance"], abs(d - cd))
            penetrating["normal"] = max(penetrating["normal"], np.linalg.norm(n - cn))
    return separated, penetrating, segment_inside


@pytest.mark.parametrize("pair", PAIRS)
def test_separated_pairs_agree_with_coal(results, pair):
    separated, penetrating, segment_inside = agreement(results, pair)
    print(f"\n{pair}: separated {separated}, penetrating {penetrating}, "
          f"capsule segment inside the box {segment_inside}")
    assert separated["count"] > POSES // 5
    tolerance = SEPARATED_TOLERANCE[pair]
    assert separated["distance"] <= tolerance
    assert separated["normal"] <= tolerance
    assert separated["points"] <= tolerance


@pytest.mark.parametrize("pair", PAIRS)
def test_penetrating_pairs_agree_with_coal_epa(results, pair):
    _, penetrating, segment_inside = agreement(results, pair)
    assert penetrating["count"] >= 20
    # The face-normal travel is never less than the least travel.
    assert segment_inside["extra_depth_min"] >= -1e-12
    assert penetrating["distance"] <= PENETRATING_TOLERANCE[pair]
    assert penetrating["normal"] <= PENETRATING_TOLERANCE[pair]
