// The page's unit table (the library's, bound as the page binds it) and
// permalink parser, in Node (no browser needed).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { UNITS, toSI, fromSI, parseNumber, numberText, formatQuantity, siOf, convertText } from '../../web/js/units.js';
import { defaultState, fromLink, toLink, readLink, scenarioOf, insScenarioOf, calculationOf } from '../../web/js/state.js';
import { simFromLink as readSim } from '../../web/js/simulation/link.js';
import { library } from './library.js';
import { defaultSizing } from '../../web/js/sizing/settings.js';

// The page's unit table and field kinds are the library's, bound as at boot.
const rotmod = await library();

// The library's scheme presets' ids (`rotmod::sim::scheme::presets`).
const SCHEME_IDS = ['continuous', 'reversing', 'two', 'two_balanced', 'four', 'fixed'];
const simFromLink = (params) => readSim(params, SCHEME_IDS);

// One of each unit in SI, from its definition (not from the table): a unit
// added to the table without a line here fails the test.
const KNOWN = {
  acceleration: { 'm/s2': 1, mg: 9.80665e-3, ug: 9.80665e-6, g: 9.80665 },
  ratio: { 1: 1, ppm: 1e-6, '%': 1e-2 },
  angle: { rad: 1, mrad: 1e-3, deg: 0.017453292519943295, arcsec: 4.84813681109536e-6 },
  rate: { 'rad/s': 1, 'deg/s': 0.017453292519943295, rpm: 0.10471975511965977 },
  // 1 °/h = π/180 rad / 3600 s.
  drift: { 'rad/s': 1, 'deg/h': 4.84813681109536e-6, 'deg/s': 0.017453292519943295, 'urad/s': 1e-6 },
  time: { s: 1, min: 60, h: 3600 },
  distance: { m: 1, km: 1000, nmi: 1852 },
  speed: { 'm/s': 1, 'km/h': 0.2777777777777778, kn: 0.5144444444444445 },
  // 1 m/s/√h = 1 m/s / 60 √s; 1 ft = 0.3048 m.
  density: { 'm/s/rts': 1, 'm/s/rth': 0.016666666666666666, 'ug/rtHz': 9.80665e-6, 'ft/s/rth': 0.00508 },
  // 1 m/s/h/√h = 1 m/s² / (3600 · 60) √s.
  walk: { 'm/s2/rts': 1, 'ug/rts': 9.80665e-6, 'm/s/h/rth': 4.6296296296296296e-6 },
  // 1 °/√h = (π/180) rad / 60 √s; 1 °/s/√Hz = (π/180) rad/√s.
  arw: { 'rad/rts': 1, 'deg/rth': 2.908882086657216e-4, 'deg/s/rtHz': 0.017453292519943295 },
  // 1 °/h/√h = (π/180) rad / 3600 s / 60 √s.
  rrw: { 'rad/s/rts': 1, 'deg/h/rth': 8.080228018492267e-8 },
};

test('every unit is what its definition says, both ways', () => {
  assert.deepEqual(Object.keys(UNITS).sort(), Object.keys(KNOWN).sort());
  for (const [kind, list] of Object.entries(UNITS)) {
    assert.equal(list[0].si, 1, `${kind}: the first unit is SI`);
    assert.deepEqual(list.map((u) => u.id).sort(), Object.keys(KNOWN[kind]).sort(), kind);
    for (const u of list) {
      const si = KNOWN[kind][u.id];
      for (const v of [1, -2.5, 1e-7, 12345.678]) {
        const got = toSI(kind, u.id, v);
        assert.ok(Math.abs(got - v * si) <= 4e-16 * Math.abs(v * si), `${kind}: ${v} ${u.id} → ${got}, not ${v * si}`);
        const back = fromSI(kind, u.id, v * si);
        assert.ok(Math.abs(back - v) <= 4e-16 * Math.abs(v), `${kind}: ${v * si} SI → ${back} ${u.id}, not ${v}`);
      }
    }
  }
});

test('the conversion factors an engineer knows', () => {
  assert.equal(toSI('acceleration', 'mg', 1), 9.80665e-3);
  assert.equal(toSI('acceleration', 'g', 1), 9.80665);
  assert.ok(Math.abs(toSI('acceleration', 'ug', 100) - 9.80665e-4) < 1e-18);
  assert.equal(toSI('ratio', 'ppm', 300), 3e-4);
  assert.equal(toSI('ratio', '%', 0.5), 0.005);
  assert.ok(Math.abs(toSI('angle', 'arcsec', 3600) - Math.PI / 180) < 1e-18);
  assert.equal(toSI('angle', 'mrad', 1), 1e-3);
  assert.ok(Math.abs(toSI('rate', 'rpm', 60) - 2 * Math.PI) < 1e-15);
  assert.ok(Math.abs(toSI('rate', 'deg/s', 180) - Math.PI) < 1e-15);
  assert.equal(toSI('time', 'min', 90), 5400);
  assert.equal(toSI('time', 'h', 1.5), 5400);
  assert.throws(() => toSI('time', 'fortnight', 1));
});

test('numbers are read strictly and written to round-trip', () => {
  for (const [t, v] of [['1', 1], ['-2.5', -2.5], ['.5', 0.5], ['1e-3', 1e-3], [' 4 ', 4], ['+7', 7]]) assert.equal(parseNumber(t), v);
  for (const t of ['', 'abc', '1,5', '0x10', 'Infinity', 'NaN', '1e', '--1', '<b>1</b>']) assert.ok(Number.isNaN(parseNumber(t)), t);
  assert.equal(numberText(0.023 / 9.80665e-3 * 9.80665e-3), '0.023');
  assert.equal(numberText(1.5), '1.5');
  assert.equal(numberText(NaN), '');
});

test('display picks a readable unit and never prints NaN', () => {
  assert.deepEqual(formatQuantity('position', 335340), { text: '335.3', unit: 'km' });
  assert.deepEqual(formatQuantity('position', -111.305), { text: '-111.3', unit: 'm' });
  assert.deepEqual(formatQuantity('velocity', 0.077842), { text: '0.07784', unit: 'm/s' });
  assert.deepEqual(formatQuantity('acceleration', 0.023), { text: '2.345', unit: 'mg' });
  assert.deepEqual(formatQuantity('velocity', NaN), { text: '—', unit: '' });
  assert.deepEqual(formatQuantity('velocity', null), { text: '—', unit: '' });
});

test('the default state is the paper\'s Table 2 in SI', () => {
  const s = scenarioOf(defaultState());
  assert.deepEqual(s.bias, [0.023, 0, 0.013]);
  assert.equal(s.duration, 5400);
  assert.equal(s.omega, 0.63);
  assert.deepEqual(s.specific_force, [0, 9.80665, 0]);
  assert.equal(s.model, 'complete');
});

test('a permalink round-trips and a bad one is refused with a reason', () => {
  const st = defaultState();
  st.values.omega = '1.26';
  st.units.bias = 'mg';
  st.log = true;
  const { state } = fromLink(`#${toLink(st)}`);
  assert.equal(state.values.omega, '1.26');
  assert.equal(state.units.bias, 'mg');
  assert.equal(state.log, true);
  assert.equal(fromLink('').state, null);
  const good = toLink(defaultState());
  const bad = [
    good.replace('bias_x=0.023', 'bias_x=%3Cimg%20src%3Dx%3E'),
    good.replace('bias_u=m%2Fs2', 'bias_u=furlong'),
    good.replace('model=complete', 'model=%3Cscript%3E'),
    `${good}&onload=1`,
    good.replace('v=2', 'v=9'),
    good.replace(/&T=[^&]*/, ''),
  ];
  for (const b of bad) assert.ok(fromLink(`#${b}`).error, b);
});

test('the INS inputs go to the library as its ins object, in SI', () => {
  const st = defaultState();
  assert.equal(st.nav, 'open');
  assert.equal(scenarioOf(st).ins, undefined, 'the open-loop scenario carries no ins');
  st.values.gb_x = '0.5';
  st.values.gsf_y = '300';
  st.values.gmis_zy = '10';
  let s = insScenarioOf(st);
  assert.ok(Math.abs(s.ins.latitude - (50 * Math.PI) / 180) < 1e-15);
  assert.ok(Math.abs(s.ins.gyro.bias[0] - 0.5 * 4.84813681109536e-6) < 1e-20);
  assert.deepEqual(s.ins.gyro.bias.slice(1), [0, 0]);
  assert.equal(s.ins.gyro.scale_factor[1], 3e-4);
  assert.ok(Math.abs(s.ins.gyro.misalignment.zy - 10 * 4.84813681109536e-6) < 1e-20);
  assert.equal(s.ins.radius, 6371000);
  assert.equal(s.ins.earth_rate, 7.292115e-5);
  assert.deepEqual(s.ins.initial, { alignment: 'none' });
  assert.deepEqual(s.bias, [0.023, 0, 0.013], 'the accelerometers as in the open loop');
  st.initial = 'given';
  st.values.pos_e = '100';
  s = insScenarioOf(st);
  assert.deepEqual(s.ins.initial, { attitude: [0, 0, 0], velocity: [0, 0], position: [0, 100] });
  // A field that is not a number reaches the library as text, to be named.
  st.values.lat = 'north';
  assert.equal(insScenarioOf(st).ins.latitude, 'north');
});

// A link as the page wrote it before the INS model (version 1): it still
// opens, on the open-loop model with the INS defaults.
const V1_LINK = 'v=1&bias_x=0.75&bias_y=0&bias_z=0.013&sf_x=0&sf_y=0&sf_z=0&mis_xy=0&mis_xz=0&mis_yx=0&mis_yz=0&mis_zx=0&mis_zy=0&dphi=0&omega=10&T=1&A_x=0&A_y=1&A_z=0&bias_u=mg&sf_u=ppm&mis_u=arcsec&dphi_u=arcsec&omega_u=deg%2Fs&T_u=h&A_u=g&model=complete&log=1&sz_p=500&sz_pu=m&sz_v=&sz_vu=m%2Fs&sz_cap=60&sz_capu=rpm&sz_cmp=entered%2Cstim300%2Cadis16488';

test('a version 1 link still reads; version 2 carries the INS model', () => {
  const old = fromLink(`#${V1_LINK}`);
  assert.equal(old.error, undefined);
  assert.equal(old.state.values.omega, '10');
  assert.equal(old.state.units.omega, 'deg/s');
  assert.equal(old.state.units.bias, 'mg');
  assert.equal(old.state.log, true);
  assert.equal(old.state.nav, 'open');
  assert.equal(old.state.values.lat, defaultState().values.lat);
  assert.ok(fromLink(`#${V1_LINK}&nav=ins`).error, 'a version 1 link has no INS entries');
  const st = defaultState();
  Object.assign(st, { nav: 'ins', initial: 'rotating' });
  st.values.gb_z = '0.01';
  st.units.gb = 'rad/s';
  const link = toLink(st);
  assert.match(link, /^v=2&/);
  const back = fromLink(`#${link}`);
  assert.equal(back.error, undefined);
  assert.deepEqual(insScenarioOf(back.state), insScenarioOf(st));
  assert.equal(back.state.nav, 'ins');
  for (const bad of [link.replace('nav=ins', 'nav=kalman'), link.replace('initial=rotating', 'initial=%3Cb%3E'),
    link.replace(/&gb_x=[^&]*/, ''), link.replace('gb_u=rad%2Fs', 'gb_u=furlong')]) {
    assert.ok(fromLink(`#${bad}`).error, bad);
  }
});

test('the simulation settings in a link are read strictly', () => {
  const entries = {
    sim_preset: 'four', sim_scheme: '{"kind":"indexed","angles":[0,3.14],"dwell":30}', sim_rate: '50', sim_runs: '123', sim_seed: '7', sim_points: '300',
    sim_vrw: '0.06', sim_vrw_u: 'm/s/rth', sim_bi: '50', sim_bi_u: 'ug', sim_bi_tau: '100', sim_bi_tau_u: 's',
    sim_brw: '0', sim_brw_u: 'ug/rts', sim_tilt_x: '10', sim_tilt_x_u: 'arcsec', sim_tilt_z: '0', sim_tilt_z_u: 'arcsec',
  };
  const link = (over) => new URLSearchParams({ ...entries, ...over });
  // The charts' switches are optional: absent is off.
  // So is the kind of bias-instability figure: absent is the Allan floor itself;
  // and the Monte Carlo's method: absent (a link from before the grid
  // method) is sample by sample, which gives that link's numbers.
  assert.deepEqual(simFromLink(link({})).sim, { ...entries, sim_refs: '0', sim_log: '0', sim_bi_kind: 'floor', sim_method: 'samples' });
  assert.deepEqual(simFromLink(link({ sim_refs: '1', sim_bi_kind: 'ieee', sim_method: 'grid' })).sim, { ...entries, sim_refs: '1', sim_log: '0', sim_bi_kind: 'ieee', sim_method: 'grid' });
  assert.match(simFromLink(link({ sim_bi_kind: 'allan' })).error, /unknown sim_bi_kind/);
  assert.match(simFromLink(link({ sim_method: 'fast' })).error, /unknown sim_method/);
  // The presets compared: absent (older links) is every one; a retired
  // preset's id is passed over, an unknown one refused.
  const retired = [{ id: 'spiral', label: 'Spiral', note: 'retired', scheme: { kind: 'fixed' } }];
  assert.equal(simFromLink(link({})).sim.sim_cmp, undefined);
  assert.equal(simFromLink(link({ sim_cmp: 'reversing,four' })).sim.sim_cmp, 'reversing,four');
  assert.equal(readSim(link({ sim_cmp: 'spiral,four' }), SCHEME_IDS, retired).sim.sim_cmp, 'four');
  assert.equal(simFromLink(link({ sim_cmp: '' })).sim.sim_cmp, '');
  assert.match(simFromLink(link({ sim_cmp: 'reversing,<b>' })).error, /unknown scheme in sim_cmp/);
  assert.match(simFromLink(link({ sim_log: 'yes' })).error, /sim_log is neither 0 nor 1/);
  assert.equal(simFromLink(new URLSearchParams('v=1')).sim, null, 'older links have none');
  for (const over of [{ sim_runs: 'many' }, { sim_vrw_u: 'furlong' }, { sim_preset: 'spiral' }, { sim_scheme: '<script>' }, { sim_scheme: '[1,2]' }, { sim_scheme: 'x'.repeat(5000) }]) {
    assert.ok(simFromLink(link(over)).error, JSON.stringify(over).slice(0, 60));
  }
  const partial = link({});
  partial.delete('sim_seed');
  assert.match(simFromLink(partial).error, /missing sim_seed/);
  // And the whole link accepts them next to the calculator's entries.
  const st = defaultState();
  st.sim = { ...entries, sim_refs: '1', sim_log: '0', sim_bi_kind: 'ieee', sim_method: 'grid', sim_cmp: 'reversing,four' };
  const back = fromLink(`#${toLink(st)}`);
  assert.equal(back.error, undefined);
  assert.deepEqual(simFromLink(back.params).sim, st.sim);
});

test('the sizing keeps how it takes the figures\' signs, and gives it to the INS model only', async () => {
  const { sizingFromLink, requirementOf } = await import('../../web/js/sizing/settings.js');
  const read = (q) => sizingFromLink(new URLSearchParams(q), ['stim300', 'adis16488']);
  assert.equal(read('sz_p=500').sizing.signs, 'worst', 'older links: the worst case');
  assert.equal(read('sz_signs=as_entered').sizing.signs, 'as_entered');
  assert.match(read('sz_signs=best').error, /unknown sz_signs/);
  const s = { ...read('sz_signs=as_entered').sizing };
  assert.equal(requirementOf(s, true).signs, 'as_entered');
  assert.equal(requirementOf(s, false).signs, undefined);
});

// Every field of the calculator is a number the library's table of limits
// names (`limits()`), and the library refuses that field just past its
// limit by the field's path, with the table's words: the page's fields and
// the library's checks are the same list.
test('every calculator field is in the library\'s table of limits, which its checks use', async () => {
  const { ALL_FIELDS } = await import('../../web/js/state.js');
  const table = rotmod.limits();
  const entry = (path) => table.find((l) => l.path === path.replace(/\[\d+\]$/, '[]') || l.path === path.replace(/\.[a-z]+$/, '.*'));
  const base = { bias: [0.023, 0, 0.013], omega: 0.63, duration: 5400, specific_force: [0, 9.80665, 0] };
  const set = (doc, path, v) => {
    const keys = path.replace(/\[(\d+)\]/g, '.$1').split('.');
    let o = doc;
    keys.slice(0, -1).forEach((k, i) => {
      o = o[k] ??= /^\d+$/.test(keys[i + 1]) ? [0, 0, 0] : {};
    });
    o[keys.at(-1)] = v;
  };
  for (const f of ALL_FIELDS) {
    const limit = entry(f.path);
    assert.ok(limit, `${f.path} is in the table`);
    const doc = structuredClone(base);
    if (f.path.startsWith('ins.')) doc.ins = { latitude: 0.8, ...(f.initial ? { initial: { attitude: [0, 0, 0], velocity: [0, 0], position: [0, 0] } } : {}) };
    if (f.path.startsWith('specific_force') || f.path.startsWith('ins.')) doc.specific_force = [0, 9.80665, 0];
    set(doc, f.path, limit.max * 1.5);
    assert.throws(() => rotmod.predict(doc), (e) => e.message.startsWith(`${f.path}: `)
      && e.message.endsWith(`is out of range; allowed: ${limit.allowed}`), `${f.path} past ${limit.max}`);
  }
});

// The page's one store read back whole from its link: calculator, sizing
// and simulation entries, by the pure codec the page boots with.
test('a whole state round-trips through its link; each unreadable part is named', () => {
  const catalog = { presets: ['stim300', 'adis16488'], schemes: SCHEME_IDS, retired: [] };
  const st = defaultState();
  Object.assign(st, { nav: 'ins', initial: 'given', log: true, preset: '', scheme: 'reversing' });
  Object.assign(st.values, { bias_x: '0.5', gb_y: '0.02', att_d: '300' });
  st.units.bias = 'mg';
  Object.assign(st.sizing, { p: '2', pu: 'km', signs: 'as_entered', cmp: ['entered', 'stim300'] });
  st.sim = {
    sim_preset: 'four', sim_scheme: '{"kind":"fixed"}', sim_rate: '50', sim_runs: '12', sim_seed: '3', sim_points: '100',
    sim_vrw: '0.06', sim_vrw_u: 'm/s/rth', sim_bi: '50', sim_bi_u: 'ug', sim_bi_tau: '100', sim_bi_tau_u: 's',
    sim_brw: '0', sim_brw_u: 'ug/rts', sim_tilt_x: '10', sim_tilt_x_u: 'arcsec', sim_tilt_z: '0', sim_tilt_z_u: 'arcsec',
    sim_arw: '0.15', sim_arw_u: 'deg/rth', sim_gbi: '0.5', sim_gbi_u: 'deg/h', sim_gbi_tau: '100', sim_gbi_tau_u: 's',
    sim_rrw: '0', sim_rrw_u: 'deg/h/rth', sim_refs: '1', sim_log: '0', sim_bi_kind: 'ieee', sim_method: 'grid',
  };
  const back = readLink(`#${toLink(st)}`, catalog);
  assert.deepEqual(back.errors, []);
  assert.deepEqual(back.state, st);
  assert.equal(toLink(back.state), toLink(st));
  // An empty link: the defaults, no error.
  assert.deepEqual(readLink('', catalog), { state: null, errors: [], note: null });
  // A bad sizing or simulation part keeps the rest and names what fell back.
  const bad = readLink(`#${toLink(st).replace('sz_signs=as_entered', 'sz_signs=best').replace('sim_runs=12', 'sim_runs=many')}`, catalog);
  assert.deepEqual(bad.errors, ['unknown sz_signs; showing the default budget', 'sim_runs is not a number; showing the default simulation settings']);
  assert.equal(bad.state.values.bias_x, '0.5');
  assert.deepEqual(bad.state.sizing, defaultSizing());
  assert.equal(bad.state.sim, null);
  assert.deepEqual(readLink('#v=7', catalog).errors, ['missing or unknown link version; showing the defaults']);
  // The rotating platform: absent (every link before the choice),
  // continuous; unknown, continuous and said; the fixed platform is not one.
  const plain = toLink(Object.assign(defaultState(), { nav: 'ins', preset: '' }));
  assert.ok(!plain.includes('c_scheme'));
  assert.equal(readLink(`#${plain}`, catalog).state.scheme, 'continuous');
  for (const id of ['spiral', 'fixed']) {
    const odd = readLink(`#${plain}&c_scheme=${id}`, catalog);
    assert.equal(odd.state.scheme, 'continuous');
    assert.deepEqual(odd.errors, ['an unknown rotating platform for the calculator; showing continuous rotation']);
  }
  assert.equal(readLink(`#${plain}&c_scheme=editor`, catalog).state.scheme, 'editor');
});

// The calculator's input on each rotating platform, as the library reads
// it: continuous rotation is the INS scenario itself; a preset by name
// is that preset at ω, whose answer is the library's own table of
// presets at T (a separate computation: one exponential per segment
// chained, against the walk along the profile); the editor's text as
// typed, or a refusal naming the field when it is not JSON.
test('the calculator sends the rotating platform chosen, and the library flies it', () => {
  const st = defaultState();
  Object.assign(st, { nav: 'ins', initial: 'static' });
  Object.assign(st.values, { gb_x: '0.5', gb_y: '0.5', gb_z: '0.5', gsf_y: '300', T: '120' });
  // The rotation axis's gyro scale factor × ω drifts the heading one way
  // turning continuously; reversing cancels it: the two differ.
  assert.deepEqual(calculationOf(st), { input: insScenarioOf(st) });
  st.scheme = 'reversing';
  const { input } = calculationOf(st);
  assert.deepEqual(input.simulation, { rotation: { preset: 'reversing' } });
  const p = rotmod.predict(input).ins;
  assert.equal(p.scheme.rotation.kind, 'reversing');
  assert.equal(p.scheme.rotation.rate, 0.63);
  const row = p.schemes.find((x) => x.id === 'reversing');
  assert.ok(Math.abs(p.rotating.horizontal - row.horizontal) <= 1e-9 * row.horizontal, `${p.rotating.horizontal} vs ${row.horizontal}`);
  const continuous = p.schemes.find((x) => x.id === 'continuous');
  assert.ok(Math.abs(p.rotating.horizontal - continuous.horizontal) > 1e-3 * continuous.horizontal, 'a scheme, not continuous rotation');
  st.scheme = 'editor';
  st.sim = { sim_scheme: '{"kind":"indexed","angles":[0,3.141592653589793],"dwell":30,"transition":4}' };
  const edited = rotmod.predict(calculationOf(st).input).ins;
  const two = edited.schemes.find((x) => x.id === 'two');
  assert.ok(Math.abs(edited.rotating.horizontal - two.horizontal) <= 1e-9 * two.horizontal, `${edited.rotating.horizontal} vs ${two.horizontal}`);
  st.sim = { sim_scheme: '{"kind": ' };
  assert.match(calculationOf(st).error, /^simulation\.rotation: /);
});

test('a unit change converts a typed number once: the SI sent is the SI typed', () => {
  // Shown in minutes, 42894.2871 s reads 714.904785, which is 42894.287099999994 s.
  assert.notEqual(toSI('time', 'min', 714.904785), 42894.2871);
  const shown = convertText('t', '42894.2871', 'time', 's', 'min');
  assert.equal(shown, '714.904785');
  assert.equal(siOf('t', shown, 'time', 'min'), 42894.2871);
  // And back to seconds, as typed; through hours too.
  assert.equal(convertText('t', convertText('t', shown, 'time', 'min', 'h'), 'time', 'h', 's'), '42894.2871');
  assert.equal(siOf('t', '42894.2871', 'time', 's'), 42894.2871);
  // An edit is read as typed; so is the same text in another unit.
  assert.equal(siOf('t', '714.9', 'time', 'min'), toSI('time', 'min', 714.9));
  convertText('u', '42894.2871', 'time', 's', 'min');
  assert.equal(siOf('u', '714.904785', 'time', 'h'), toSI('time', 'h', 714.904785));
  assert.ok(Number.isNaN(siOf('v', 'abc', 'time', 's')));
});
