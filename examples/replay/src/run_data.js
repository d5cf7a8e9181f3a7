// The run data as the page writer encodes it: every series a little-endian float32 array in
// base64 (time [n], poses [n x links x 7: position, quaternion x y z w], corners [n x corners x 3],
// frames [n x frames x 7] (the interaction ports' frames, posed as the links), the series [n] or
// [n x 3] or [n x 4] or [n x corners]; each partner (a box): its size, poses [n x 7] and grips
// [n x 2 x 3], the points of the box nearest to the left and right hand).

export function decodeFloat32(text) {
  const bytes = Uint8Array.from(atob(text), (c) => c.charCodeAt(0));
  return new Float32Array(bytes.buffer);
}

function checkLength(name, array, expected) {
  if (array.length !== expected) {
    throw new Error(`run data: ${name} holds ${array.length} values, expected ${expected}`);
  }
  return array;
}

export function decodeRun(run, model) {
  const n = run.n;
  const time = checkLength('time', decodeFloat32(run.time), n);
  const series = {};
  for (const [name, text] of Object.entries(run.series)) {
    const values = decodeFloat32(text);
    if (values.length % n !== 0) throw new Error(`run data: ${name} is not ${n} samples long`);
    series[name] = values;
  }
  return {
    label: run.label,
    n,
    end: run.end,
    time,
    poses: checkLength('poses', decodeFloat32(run.poses), n * model.links.length * 7),
    corners: checkLength('corners', decodeFloat32(run.corners), n * model.corners * 3),
    frames: checkLength('frames', decodeFloat32(run.frames), n * model.frames.length * 7),
    series,
    partners: run.partners.map((p, k) => decodePartner(p, n, k)),
  };
}

function decodePartner(partner, n, k) {
  return {
    kind: partner.kind,
    size: partner.size,
    poses: checkLength(`partner ${k} poses`, decodeFloat32(partner.poses), n * 7),
    grips: checkLength(`partner ${k} grips`, decodeFloat32(partner.grips), n * 6),
  };
}

// The last sample at or before t (the first for t before the run, the last after it).
export function sampleIndex(time, t) {
  let lo = 0;
  let hi = time.length - 1;
  if (t >= time[hi]) return hi;
  const eps = 1e-6;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (time[mid] <= t + eps) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}
