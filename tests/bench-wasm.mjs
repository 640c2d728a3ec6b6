// Times calls into the wasm module (web/pkg/puma560.js) from Node and reports
// the median ns per call. Run by `cargo xtask bench` after the build, or
// directly: `node tests/bench-wasm.mjs [name-filter]`.
//
// Method: each benchmark is calibrated to a batch of N calls lasting at least
// MIN_BATCH_MS, warmed up with one batch, then timed over BATCHES batches;
// the per-call time of every batch is kept and the median reported (with the
// fastest and slowest batch, to show the spread).
//
// The `random_poses_4000` benchmarks make one JS call per pose over the same
// 4,000 random joint vectors as the criterion group of that name (the same
// SplitMix64, in BigInt), check once that the results are right, and report
// ns per pose. The "flat" report then makes 200,000 unfreed ikine + jtraj
// calls and shows that neither the time per call nor the memory grows.
//
// `robot.ikineLM` is timed on the Robotics Toolbox's own targets
// (tests/fixtures/ikine-lm-baseline.json: 50 a model for its 24 DH arms, each
// seeded from the same q0 the toolbox's `ikine_LM` was), checked first, and
// reported against the toolbox's median time a solve from Python.

import { readFileSync, mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const PKG_JS = join(ROOT, 'web', 'pkg', 'puma560.js');
const PKG_WASM = join(ROOT, 'web', 'pkg', 'puma560_bg.wasm');
const RESULTS = join(ROOT, 'tests', 'results', 'bench-wasm.json');

const BATCHES = 21;
const MIN_BATCH_MS = 20;
const MAX_ITERATIONS = 10_000_000;

/** Loads the wasm-bindgen `--target web` module in Node; also returns the wasm exports. */
async function loadModule() {
  const mod = await import(pathToFileURL(PKG_JS).href);
  const wasm = await mod.default({ module_or_path: readFileSync(PKG_WASM) });
  return { mod, wasm };
}

const { mod, wasm } = await loadModule();
const robot = mod.Robot.puma560();
const qA = robot.named('qA');
const qB = robot.named('qB');

// ===========================================================================
// BENCHMARKS: each { name, native, perCall, fn } makes ONE call (returning
// its result so the JIT cannot drop it). `native` names the criterion bench
// (target/criterion/<native>/new/estimates.json) that does the same work in
// Rust, and `perCall` how many of those native units one JS call does, so
// the report can print the wasm/native ratio from the same run.
// ===========================================================================
const qN = robot.named('qn');
const tN = robot.fkine(qN);
const t36 = Float64Array.from({ length: 36 }, (_, i) => i * 0.056);
const out16 = new Float64Array(16);
const MANY = 1000;
const qsMany = new Float64Array(MANY * 6);
for (let i = 0; i < qsMany.length; i++) qsMany[i] = Math.sin(0.37 * i);

// The criterion group `random_poses_4000` (crates/kinematics/benches): the
// same POSES random joint vectors inside the limits, ikine targets fkine(q)
// with qref zeros. Its estimates are per POSES poses; we report per pose.
const POSES = 4000;
const randomQs = randomJoints(robot, POSES);
const randomTs = randomQs.map((q) => robot.fkine(q));
const zeros6 = new Float64Array(6);
const jogStep = [1e-3, 0, 0, 0, 0, 0];
// The 20-move program the native check_program_20 bench checks (shared file).
// The toolbox's ikine_LM targets: one Robot per arm, the targets in its order.
const LM = JSON.parse(readFileSync(join(ROOT, 'tests', 'fixtures', 'ikine-lm-baseline.json'), 'utf8'));
const lmTargets = Object.entries(LM.models).flatMap(([name, m]) => {
  const arm = mod.Robot.model(name);
  return m.targets.map((t) => ({ arm, name, T: Float64Array.from(t.T.flat()), q0: Float64Array.from(t.q0) }));
});

const PROGRAM_20 = readFileSync(join(ROOT, 'crates', 'kinematics', 'benches', 'program20.json'), 'utf8');
const PROGRAM_OPTIONS = { dt: 0.01, qdmax: [2, 2, 2, 4, 4, 4] };

/** Runs `call(i)` for every random pose; returns the last result. */
function overPoses(call) {
  let last;
  for (let i = 0; i < POSES; i++) last = call(i);
  return last;
}

// `poses`: how many poses one `fn` call covers, in JS and in the native
// bench alike; the report divides both by it (ns per pose).
const BENCHMARKS = [
  { name: 'robot.fkine(qn)', native: 'fkine', perCall: 1, fn: () => robot.fkine(qN) },
  { name: 'robot.fkineInto(qn, out)', native: 'fkine', perCall: 1, fn: () => robot.fkineInto(qN, out16) },
  { name: 'robot.fkineAll(qn)', native: 'fkine_all', perCall: 1, fn: () => robot.fkineAll(qN) },
  // Plain values: nothing to free.
  { name: 'robot.ikine(T, qn) (all 8)', native: 'ikine_all', perCall: 1, fn: () => robot.ikine(tN, qN) },
  { name: 'robot.jacob0(qn)', native: 'jacob0', perCall: 1, fn: () => robot.jacob0(qN) },
  { name: `robot.fkineMany(${MANY} poses)`, native: 'fkine_many_1000', perCall: 1, fn: () => robot.fkineMany(qsMany) },
  { name: 'jtraj(qA, qB, t) 36 samples', native: 'jtraj_paper_36', perCall: 1, fn: () => mod.jtraj(qA, qB, t36) },
  {
    name: `robot.fkine(q) ${POSES} random`,
    native: 'random_poses_4000/fkine',
    perCall: 1,
    poses: POSES,
    fn: () => overPoses((i) => robot.fkine(randomQs[i])),
  },
  {
    name: `robot.fkineInto(q, out) ${POSES} random`,
    native: 'random_poses_4000/fkine',
    perCall: 1,
    poses: POSES,
    fn: () => overPoses((i) => robot.fkineInto(randomQs[i], out16)),
  },
  {
    name: `robot.fkineAll(q) ${POSES} random`,
    native: 'random_poses_4000/fkine_all',
    perCall: 1,
    poses: POSES,
    fn: () => overPoses((i) => robot.fkineAll(randomQs[i])),
  },
  {
    name: `robot.ikine(T, 0) (all 8) ${POSES} random`,
    native: 'random_poses_4000/ikine_all',
    perCall: 1,
    poses: POSES,
    fn: () => overPoses((i) => robot.ikine(randomTs[i], zeros6)),
  },
  {
    name: `robot.jog(q, +1 mm x, 'world') ${POSES} random`,
    native: 'random_poses_4000/jog',
    perCall: 1,
    poses: POSES,
    fn: () => overPoses((i) => robot.jog(randomQs[i], jogStep, 'world')),
  },
  {
    name: 'robot.checkProgram(20 moves, dt 10 ms)',
    native: 'check_program_20',
    perCall: 1,
    fn: () => robot.checkProgram(PROGRAM_20, PROGRAM_OPTIONS),
  },
  {
    name: `robot.ikineLM(T, q0) ${lmTargets.length} toolbox targets`,
    native: null,
    toolboxMs: LM.total.ikine_lm.median_ms,
    perCall: 1,
    poses: lmTargets.length,
    fn: () => {
      let last;
      for (const { arm, T, q0 } of lmTargets) {
        try {
          last = arm.ikineLM(T, q0);
        } catch (e) {
          last = e;
        }
      }
      return last;
    },
  },
  {
    name: `robot.jacob0(q) ${POSES} random`,
    native: 'random_poses_4000/jacob0',
    perCall: 1,
    poses: POSES,
    fn: () => overPoses((i) => robot.jacob0(randomQs[i])),
  },
];

/**
 * `n` joint vectors uniform inside the limits, exactly as the native
 * `random_joints` (SplitMix64 seeded 0x5EED_0560, joints 1…6 per pose), so
 * both benches time the same poses. BigInt keeps the 64-bit arithmetic exact.
 */
function randomJoints(robot, n) {
  const M = (1n << 64n) - 1n;
  let state = 0x5eed0560n;
  const uniform = (lo, hi) => {
    state = (state + 0x9e3779b97f4a7c15n) & M;
    let z = state;
    z = ((z ^ (z >> 30n)) * 0xbf58476d1ce4e5b9n) & M;
    z = ((z ^ (z >> 27n)) * 0x94d049bb133111ebn) & M;
    z ^= z >> 31n;
    return lo + (hi - lo) * (Number(z >> 11n) / 2 ** 53);
  };
  const lim = robot.qlim(); // min1, max1, …, min6, max6
  const qs = [];
  for (let k = 0; k < n; k++) qs.push(Float64Array.from({ length: 6 }, (_, i) => uniform(lim[2 * i], lim[2 * i + 1])));
  return qs;
}

const maxAbsDiff = (a, b) => {
  if (a.length !== b.length) return Infinity;
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
};
const wrap = (x) => Math.atan2(Math.sin(x), Math.cos(x));

/**
 * Checks once, before timing, that the calls the random benches time give
 * the right answers on those poses, so the bench cannot time garbage.
 * Throws on the first wrong result; returns a summary.
 */
function verify() {
  const TOL = 1e-9;
  const fail = (what, i, detail) => {
    throw new Error(`bench-wasm: ${what} is wrong at random pose ${i} (q = [${Array.from(randomQs[i])}]): ${detail}`);
  };
  const lim = robot.qlim();
  let worstRoundTrip = 0;
  let worstRecovery = 0;
  let worstJacobian = 0;
  let solutions = 0;
  for (let i = 0; i < POSES; i++) {
    const q = randomQs[i];
    for (let j = 0; j < 6; j++) {
      if (!(q[j] >= lim[2 * j] && q[j] <= lim[2 * j + 1])) fail('the random pose', i, `joint ${j + 1} outside the limits`);
    }
    const t = robot.fkine(q);
    if (t.length !== 16 || maxAbsDiff(t, randomTs[i]) !== 0) fail('fkine', i, 'not repeatable');
    const last = t.slice(12);
    if (maxAbsDiff(last, [0, 0, 0, 1]) !== 0) fail('fkine', i, `last row [${Array.from(last)}]`);
    robot.fkineInto(q, out16);
    if (maxAbsDiff(out16, t) !== 0) fail('fkineInto', i, 'differs from fkine');
    const all = robot.fkineAll(q);
    if (all.length !== 96) fail('fkineAll', i, `${all.length} numbers, not 96`);
    // ikine round trip: every solution reaches T, and one of them is q.
    const sols = robot.ikine(t, zeros6);
    if (!Array.isArray(sols) || sols.length !== 8) fail('ikine', i, `${sols?.length} solutions, not 8`);
    let nearest = Infinity;
    for (const s of sols) {
      if (!(s.q instanceof Float64Array) || s.q.length !== 6) fail('ikine', i, `solution ${s.config} has no q`);
      if (typeof s.config !== 'string' || typeof s.withinLimits !== 'boolean' || typeof s.wristSingular !== 'boolean') {
        fail('ikine', i, `solution fields ${JSON.stringify(Object.keys(s))}`);
      }
      const d = maxAbsDiff(robot.fkine(s.q), t);
      worstRoundTrip = Math.max(worstRoundTrip, d);
      if (!(d <= TOL)) fail('ikine', i, `fkine(solution ${s.config}) is ${d} from T`);
      nearest = Math.min(nearest, Math.max(...Array.from(s.q, (x, j) => Math.abs(wrap(x - q[j])))));
      solutions++;
    }
    worstRecovery = Math.max(worstRecovery, nearest);
    if (!(nearest <= 1e-6)) fail('ikine', i, `no solution is q (nearest ${nearest} rad)`);
    // jacob0: its linear-velocity rows against central differences of fkine.
    if (i % 100 === 0) {
      const jac = robot.jacob0(q);
      if (jac.length !== 36) fail('jacob0', i, `${jac.length} numbers, not 36`);
      const h = 1e-6;
      for (let c = 0; c < 6; c++) {
        const qp = Float64Array.from(q);
        const qm = Float64Array.from(q);
        qp[c] += h;
        qm[c] -= h;
        const tp = robot.fkine(qp);
        const tm = robot.fkine(qm);
        for (let r = 0; r < 3; r++) {
          const fd = (tp[4 * r + 3] - tm[4 * r + 3]) / (2 * h);
          const d = Math.abs(jac[6 * r + c] - fd);
          worstJacobian = Math.max(worstJacobian, d);
          if (!(d <= 1e-6)) fail('jacob0', i, `J[${r}][${c}] = ${jac[6 * r + c]}, finite difference ${fd}`);
        }
      }
    }
  }
  // ikineLM on the toolbox's targets: how many it solves to 1e-9 inside the limits.
  let lmSolved = 0;
  for (const { arm, T, q0 } of lmTargets) {
    try {
      const s = arm.ikineLM(T, q0);
      if (s.withinLimits && maxAbsDiff(arm.fkine(s.q), T) <= TOL) lmSolved++;
    } catch (e) {
      if (e.kind !== 'NotSolved') throw e;
    }
  }
  if (lmSolved < 0.99 * lmTargets.length) {
    throw new Error(`bench-wasm: ikineLM solved only ${lmSolved} of ${lmTargets.length} toolbox targets`);
  }
  const summary = {
    poses: POSES,
    first_pose: Array.from(randomQs[0]),
    ikine_solutions_checked: solutions,
    worst_fkine_of_ikine: worstRoundTrip,
    worst_recovered_q_rad: worstRecovery,
    worst_jacobian_vs_finite_difference: worstJacobian,
    ikine_lm_toolbox_targets: lmTargets.length,
    ikine_lm_solved_1e9: lmSolved,
  };
  console.log(
    `bench-wasm: verified ${POSES} random poses: fkine·ikine round trip ≤ ${worstRoundTrip.toExponential(1)} ` +
      `over ${solutions} solutions, q recovered to ${worstRecovery.toExponential(1)} rad, ` +
      `jacob0 vs finite differences ≤ ${worstJacobian.toExponential(1)}; ikineLM solved ${lmSolved} of ` +
      `${lmTargets.length} toolbox targets to 1e-9 (the toolbox's ikine_LM: ` +
      `${(100 * LM.total.ikine_lm.success_1e9).toFixed(0)} % to 1e-9, ${(100 * LM.total.ikine_lm.success_1e4).toFixed(0)} % to 1e-4)`,
  );
  return summary;
}
// ===========================================================================

/** Median ns of the native criterion bench `name` from the last `cargo bench`, or null. */
function nativeNs(name) {
  try {
    const est = JSON.parse(readFileSync(join(ROOT, 'target', 'criterion', name, 'new', 'estimates.json'), 'utf8'));
    return est.median.point_estimate;
  } catch {
    return null;
  }
}

/** Runs `fn` `n` times; returns elapsed nanoseconds. */
function timeBatch(fn, n) {
  let sink;
  const start = process.hrtime.bigint();
  for (let i = 0; i < n; i++) sink = fn();
  const elapsed = Number(process.hrtime.bigint() - start);
  keep(sink);
  return elapsed;
}

let kept = 0;
/** Consumes a result so the JIT cannot drop the call that made it. */
function keep(value) {
  if (value === undefined) kept++;
}

/** The number of calls for one batch to last at least MIN_BATCH_MS. */
function calibrate(fn) {
  let n = 1;
  while (n < MAX_ITERATIONS && timeBatch(fn, n) < MIN_BATCH_MS * 1e6) n *= 2;
  return n;
}

/** Median, min and max ns/call of `fn` over BATCHES batches. */
function measure(fn) {
  const iterations = calibrate(fn);
  timeBatch(fn, iterations); // warm-up
  const perCall = [];
  for (let b = 0; b < BATCHES; b++) perCall.push(timeBatch(fn, iterations) / iterations);
  perCall.sort((x, y) => x - y);
  return {
    iterations,
    batches: BATCHES,
    median_ns: perCall[Math.floor(perCall.length / 2)],
    min_ns: perCall[0],
    max_ns: perCall[perCall.length - 1],
  };
}

/**
 * 200,000 iterations of ikine + jtraj without freeing anything: mean µs per
 * iteration of the first and last 20,000, and the growth of the wasm memory
 * and of the process's resident set. Plain values leave nothing in the wasm
 * heap, so all of it should stay flat.
 */
function flatReport() {
  const ITERATIONS = 200_000;
  const BLOCK = 20_000;
  const wasmBytes = () => wasm.memory.buffer.byteLength;
  const before = { wasm: wasmBytes(), rss: process.memoryUsage().rss };
  const blocks = [];
  let sink;
  for (let done = 0; done < ITERATIONS; done += BLOCK) {
    const start = process.hrtime.bigint();
    for (let i = 0; i < BLOCK; i++) {
      sink = robot.ikine(tN, qN);
      sink = mod.jtraj(qA, qB, mod.colon(0.056, 2));
    }
    blocks.push(Number(process.hrtime.bigint() - start) / BLOCK / 1e3);
  }
  keep(sink);
  const after = { wasm: wasmBytes(), rss: process.memoryUsage().rss };
  const r = {
    iterations: ITERATIONS,
    call: 'robot.ikine(T, qn) + jtraj(qA, qB, colon(0.056, 2)), nothing freed',
    block: BLOCK,
    block_mean_us: blocks,
    first_mean_us: blocks[0],
    last_mean_us: blocks[blocks.length - 1],
    time_ratio_last_over_first: blocks[blocks.length - 1] / blocks[0],
    wasm_memory_before_bytes: before.wasm,
    wasm_memory_after_bytes: after.wasm,
    wasm_memory_growth_bytes: after.wasm - before.wasm,
    rss_before_bytes: before.rss,
    rss_after_bytes: after.rss,
    rss_growth_bytes: after.rss - before.rss,
  };
  const mib = (b) => `${(b / 2 ** 20).toFixed(1)} MiB`;
  console.log(`flat over ${ITERATIONS.toLocaleString('en')} unfreed calls (${r.call}):`);
  console.log(
    `  mean per iteration: first ${BLOCK.toLocaleString('en')} ${r.first_mean_us.toFixed(2)} µs, ` +
      `last ${BLOCK.toLocaleString('en')} ${r.last_mean_us.toFixed(2)} µs (×${r.time_ratio_last_over_first.toFixed(2)}); ` +
      `blocks [${blocks.map((b) => b.toFixed(2)).join(', ')}] µs`,
  );
  console.log(
    `  wasm memory: ${mib(before.wasm)} → ${mib(after.wasm)} (+${r.wasm_memory_growth_bytes} bytes); ` +
      `rss: ${mib(before.rss)} → ${mib(after.rss)} (${r.rss_growth_bytes >= 0 ? '+' : ''}${mib(r.rss_growth_bytes)})`,
  );
  return r;
}

function main() {
  const filter = process.argv[2] ?? '';
  const selected = BENCHMARKS.filter((b) => b.name.includes(filter));
  const runFlat = filter === '' || 'flat'.includes(filter);
  if (selected.length === 0 && !runFlat) {
    console.log(`bench-wasm: nothing to time matching "${filter}"`);
    return;
  }
  const verification = verify();
  const results = [];
  for (const bench of selected) {
    const { name, fn } = bench;
    const poses = bench.poses ?? 1;
    const m = measure(fn);
    const r = {
      name,
      unit: poses === 1 ? 'call' : 'pose',
      poses_per_batch_call: poses,
      iterations: m.iterations,
      batches: m.batches,
      median_ns: m.median_ns / poses,
      min_ns: m.min_ns / poses,
      max_ns: m.max_ns / poses,
    };
    const native = bench.native === null ? null : nativeNs(bench.native);
    r.native = bench.native;
    r.native_ns = native === null ? null : (native * bench.perCall) / poses;
    r.ratio = native === null ? null : r.median_ns / r.native_ns;
    if (bench.toolboxMs) {
      r.toolbox_median_ms = bench.toolboxMs;
      r.faster_than_toolbox = (bench.toolboxMs * 1e6) / r.median_ns;
    }
    results.push(r);
    const ratio = bench.toolboxMs
      ? `the toolbox's ikine_LM from Python ${bench.toolboxMs.toFixed(2)} ms: ×${r.faster_than_toolbox.toFixed(0)} faster`
      : r.ratio === null
        ? `native ${bench.native}: run cargo bench first`
        : `native ${r.native_ns.toFixed(1)} ns, ×${r.ratio.toFixed(2)}`;
    console.log(
      `${name.padEnd(40)} ${r.median_ns.toFixed(1).padStart(10)} ns/${r.unit.padEnd(4)}  ${ratio}  ` +
        `(min ${r.min_ns.toFixed(1)}, max ${r.max_ns.toFixed(1)}; ${r.batches}×${r.iterations}` +
        `${poses === 1 ? '' : `×${poses}`})`,
    );
  }
  const flat = runFlat ? flatReport() : null;
  mkdirSync(dirname(RESULTS), { recursive: true });
  writeFileSync(RESULTS, JSON.stringify({ node: process.version, verification, results, flat }, null, 2) + '\n');
  console.log(`bench-wasm: wrote ${RESULTS}`);
}

try {
  main();
} finally {
  robot?.free?.();
}
