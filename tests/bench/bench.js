// Times the WASM build in the browser, with the same workloads as the
// native criterion benches (crate/benches/sim.rs, predict.rs).
import init, * as rotmod from '../pkg/rotmod.js';

const SCENARIO = {
  bias: [0.023, 0, 0.013], scale_factor: [3e-4, 2e-4, -1e-4], misalignment: { xz: 1e-4 },
  angle_error: 1e-4, omega: 0.63, duration: 100, specific_force: [0, 9.80665, 0],
};
const SIM = { sample_rate: 10000, rotation: { kind: 'continuous', rate: 0.63 }, tilt: [1e-5, 0], seed: 1, runs: 1, points: 1000 };
const NOISE = { vrw: [1e-3, 1e-3, 1e-3], bias_instability: [5e-4, 5e-4, 5e-4], correlation_time: [300, 300, 300], bias_random_walk: [1e-6, 1e-6, 1e-6] };

// The INS benchmarks' mission and every noise term of a STIM300 (as crate/benches/sim.rs).
const INS_CASE = {
  bias: [0.023, 0, 0.013], scale_factor: [3e-4, 2e-4, -1e-4], omega: 0.63, duration: 100, specific_force: [0, 9.80665, 0],
  ins: { latitude: 0.8727, gyro: { bias: [2.4e-5, 2.4e-5, 2.4e-5], scale_factor: [5e-4, 5e-4, 5e-4] }, initial: { alignment: 'static' } },
};
const INS_NOISE = {
  vrw: [1e-3, 1e-3, 1e-3], bias_instability: [8e-4, 8e-4, 8e-4], correlation_time: [300, 300, 300], bias_random_walk: [1e-6, 1e-6, 1e-6],
  gyro: { arw: [4.4e-5, 4.4e-5, 4.4e-5], bias_instability: [3.9e-6, 3.9e-6, 3.9e-6], correlation_time: [300, 300, 300], rate_random_walk: [1e-8, 1e-8, 1e-8] },
};

// The fastest of `reps` timed calls, after untimed ones (three, and 0.3 s
// at least): V8 starts WASM in its baseline compiler and tiers hot
// functions up while running, so the first calls are not the optimised code.
function best(reps, fn) {
  const start = performance.now();
  for (let i = 0; i < 3 || performance.now() - start < 300; i++) fn();
  let min = Infinity;
  for (let i = 0; i < reps; i++) {
    const t0 = performance.now();
    fn();
    min = Math.min(min, performance.now() - t0);
  }
  return min / 1000;
}

async function main() {
  await init();
  const quiet = () => {};
  const samples = SCENARIO.duration * SIM.sample_rate;
  const out = {};
  for (const [name, sim] of [['noiseless', SIM], ['all_noise', { ...SIM, noise: NOISE }]]) {
    const input = { ...SCENARIO, simulation: sim };
    out[name] = samples / best(8, () => rotmod.simulateOne(input, quiet));
  }
  // Sample by sample: the per-sample engine's speed.
  const mc = { ...SCENARIO, simulation: { ...SIM, noise: NOISE, runs: 10, method: 'samples' } };
  out.monte_carlo = (10 * samples) / best(3, () => rotmod.simulateRuns(mc, 0, 10, quiet));
  // The INS model's Monte Carlo, every noise term (crate/benches/sim.rs, ins_10_runs_of_1M).
  const ins = { ...INS_CASE, simulation: { ...SIM, tilt: [0, 0], noise: INS_NOISE, runs: 10, method: 'samples' } };
  out.ins_monte_carlo = (10 * samples) / best(3, () => rotmod.simulateRuns(ins, 0, 10, quiet));
  // The grid method, a whole Monte Carlo on one thread (its runs, then the
  // statistics with the noiseless path, the envelope and the exact radii):
  // 90 min at 100 Hz, 500 points, every noise term (crate/benches/sim.rs, grid).
  const grid = (model, runs) => {
    const input = { ...model, duration: 5400, simulation: { ...SIM, sample_rate: 100, tilt: [0, 0], points: 500, noise: model.ins ? INS_NOISE : NOISE, runs } };
    return best(2, () => {
      const share = rotmod.simulateRuns(input, 0, runs, quiet);
      rotmod.simulationStats(input, share.values, share.finals);
    });
  };
  out.grid_ins_1000 = grid(INS_CASE, 1000);
  out.grid_ins_10000 = grid(INS_CASE, 10000);
  out.grid_open_loop_1000 = grid(SCENARIO, 1000);
  // crate/benches/predict.rs: the paper's case, and every error source at once.
  const tableCase = { bias: [0.023, 0, 0.013], omega: 0.63, duration: 5400, specific_force: [0, 9.80665, 0] };
  const full = { ...SCENARIO, misalignment: { xz: 1e-4, yx: -2e-4 }, duration: 5400 };
  const n = 200;
  out.predict_table2 = best(5, () => { for (let i = 0; i < n; i++) rotmod.predict(tableCase); }) / n;
  out.predict_full = best(5, () => { for (let i = 0; i < n; i++) rotmod.predict(full); }) / n;
  // Sizing (crate/benches/size.rs): the STIM300 / 2 h / 500 m answers, the
  // 200 × 200 (ω, T) sweep, and the same sweep drawn as the page's heat map.
  const mg = 9.80665e-3;
  const stim = {
    bias: [0.75 * mg, 0.75 * mg, 0.75 * mg], scale_factor: [3e-4, 3e-4, 3e-4],
    misalignment: { xy: 1e-3, xz: 1e-3, yx: 1e-3, yz: 1e-3, zx: 1e-3, zy: 1e-3 },
    omega: 0.63, duration: 7200, specific_force: [0, 9.80665, 0],
  };
  out.size = best(5, () => rotmod.size({ ...stim, requirement: { position: 500 } }));
  const W = '0.000628:6.283:200';
  const T = '720:14400:200';
  out.sweep_200 = best(5, () => rotmod.sweep(stim, W, T));
  const canvas = document.createElement('canvas');
  canvas.width = 900;
  canvas.height = 360;
  document.body.append(canvas);
  // The page's heat map for this requirement: the same 200 × 200 axes as W and T.
  out.heatmap_200 = best(5, () => rotmod.drawSizingHeatmap(canvas, { ...stim, requirement: { position: 500, max_rate: 6.283 } }, 1));
  window.__bench = out;
  document.getElementById('status').textContent = JSON.stringify(out);
}

main().catch((e) => { window.__bench = { error: String(e) }; });
