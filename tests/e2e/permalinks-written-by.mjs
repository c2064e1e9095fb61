// Links as the page of an earlier commit wrote them, with the scenario
// (SI) that page computed on: what tests/e2e/permalinks.json holds, made by
//   git archive C web/js | tar -x -C DIR && echo '{"type":"module"}' > DIR/package.json
//   node tests/e2e/permalinks-written-by.mjs DIR C
// for each commit C, the outputs' entries joined under "links".
const [dir, c] = process.argv.slice(2);
const root = `${dir}/web/js`;
const st = await import(`${root}/state.js`);
const SIM = {
  sim_preset: 'four', sim_scheme: JSON.stringify({ kind: 'indexed', angles: [0, Math.PI, Math.PI / 2, 1.5 * Math.PI], dwell: 30, transition: 4 }),
  sim_rate: '100', sim_runs: '20', sim_seed: '7', sim_points: '50',
  sim_vrw: '0.06', sim_vrw_u: 'm/s/rth', sim_bi: '50', sim_bi_u: 'ug', sim_bi_tau: '300', sim_bi_tau_u: 's', sim_brw: '0', sim_brw_u: 'ug/rts',
  sim_tilt_x: '0', sim_tilt_x_u: 'arcsec', sim_tilt_z: '10', sim_tilt_z_u: 'arcsec',
  sim_arw: '0.15', sim_arw_u: 'deg/rth', sim_gbi: '0.5', sim_gbi_u: 'deg/h', sim_gbi_tau: '100', sim_gbi_tau_u: 's', sim_rrw: '0', sim_rrw_u: 'deg/h/rth',
  sim_refs: '1', sim_log: '0', sim_bi_kind: 'floor',
};
let simKeys = null;
for (const f of ['simulate.js', 'simulation/panel.js', 'simulation/link.js']) {
  try { simKeys = (await import(`${root}/${f}`)).SIM_KEYS; if (simKeys) break; } catch { /* not in this version */ }
}
const out = [];
const base = () => st.defaultState();
const add = (what, s) => {
  const ins = s.nav === 'ins';
  const scenario = ins ? st.insScenarioOf(s) : st.scenarioOf(s);
  out.push({ written_by: c, what, link: st.toLink(s), scenario });
};
add('the defaults (Table 2)', base());
{ const s = base(); Object.assign(s.values, { bias_x: '0.75', bias_z: '0.4', sf_x: '300', sf_z: '250', mis_xy: '20', mis_zx: '-15', dphi: '5', omega: '10', T: '2', A_x: '0.1', A_y: '1' }); Object.assign(s.units, { bias: 'mg', omega: 'rpm', T: 'h' }); s.log = true; add('a tactical MEMS at 10 rpm for 2 h, log axes', s); }
{ const s = base(); s.model = 'paper17'; s.values.omega = '0'; add('the paper\'s eq. 17 on a fixed platform', s); }
if (base().sizing) { const s = base(); Object.assign(s.sizing, { p: '1', pu: 'km', v: '0.5', vu: 'm/s' }); add('sizing for 1 km and 0.5 m/s', s); }
if (simKeys) { const s = base(); s.sim = Object.fromEntries(simKeys.filter((k) => k in SIM).map((k) => [k, SIM[k]])); s.values.T = '10'; add('a four-position simulation, 20 runs at 100 Hz with datasheet noise', s); }
if ('nav' in base()) {
  const s = base(); s.nav = 'ins'; s.initial = 'static'; Object.assign(s.values, { gb_x: '0.5', gb_y: '0.5', gb_z: '0.5', gsf_y: '100', lat: '45' }); add('the INS model, statically aligned, 0.5 °/h gyros', s);
  const r = base(); r.nav = 'ins'; r.initial = 'given'; Object.assign(r.values, { att_n: '20', att_e: '-10', att_d: '300', vel_n: '0.1', pos_e: '30' }); add('the INS model from given initial errors', r);
}
console.log(JSON.stringify(out));
