// Wiring: state ⇄ form ⇄ library ⇄ results and charts. The page computes
// nothing itself; every number comes from the WASM build.

import { defaultState, fromLink, scenarioOf, toLink } from './state.js';
import { buildForm, writeForm, readForm, convertGroup, clearErrors, showError, applyPreset } from './form.js';
import { renderMain, renderSummary, renderBreakdown, renderTable2 } from './results.js';
import { Charts, CHARTS, fit, drawn, afterFrame } from './charts.js';
import { download, resultsJson, resultsCsv, curvesCsv, chartSvg, chartExports } from './export.js';
import { loadEngine, newWorker } from './engine.js';
import { displayUnit } from './units.js';
import { SCHEMES, buildPanel, simulationOf, applyNoisePreset, Runner, linesFor, renderSimTable, renderCompareTable, simSettings, simFromLink, applySimSettings, schemeWords } from './simulate.js';
import { buildSizePanel, readSizing, requirementOf, answerLines, renderAnswers, withSensor, renderCompare, sizingFromLink, ENTERED } from './size.js';

const DEBOUNCE_MS = 120;

function $(id) {
  return document.getElementById(id);
}

function notice(text, kind = 'info') {
  const n = $('notice');
  n.textContent = text;
  n.className = `notice ${kind}`;
  n.hidden = text === '';
}

function errorText(e) {
  return e instanceof Error ? e.message : String(e);
}

async function start() {
  const params = new URLSearchParams(window.location.search);
  if (params.get('embed') === '1') document.body.classList.add('embed');

  let engine;
  try {
    engine = await loadEngine();
  } catch (e) {
    notice(`The calculator could not start: ${errorText(e)}`, 'error');
    return;
  }

  const presets = engine.presets();
  let state = defaultState();
  const link = fromLink(window.location.hash);
  if (link.error) {
    notice(`This link could not be read (${link.error}); showing the defaults.`, 'error');
  } else if (link.state) {
    state = link.state;
    const sz = sizingFromLink(link.params, presets.map((p) => p.id));
    if (sz.error) notice(`This link could not be read (${sz.error}); showing the default budget.`, 'error');
    else state.sizing = sz.sizing;
  }

  // Each drawn chart's SVG, for its export button.
  const svgs = new Map();
  chartExports((id) => {
    try {
      return svgs.has(id) ? svgs.get(id)() : null;
    } catch (e) {
      notice(errorText(e), 'error');
      return null;
    }
  });

  buildForm($('form'), onChange);
  const presetSelect = $('preset');
  for (const p of presets) {
    const o = document.createElement('option');
    o.value = p.id;
    o.textContent = p.name;
    presetSelect.append(o);
  }
  presetSelect.value = state.preset;
  $('log').checked = state.log;

  let last = null;
  const charts = new Charts(engine, $('readout'), $('cursor'), (e) => notice(errorText(e), 'error'));

  function showPreset() {
    const p = presets.find((x) => x.id === presetSelect.value);
    const box = $('preset-source');
    box.replaceChildren();
    if (!p) {
      box.textContent = 'Your own values.';
      return;
    }
    const src = document.createElement('p');
    src.textContent = `Source: ${p.source}`;
    const ul = document.createElement('ul');
    for (const n of p.notes) {
      const li = document.createElement('li');
      li.textContent = n;
      ul.append(li);
    }
    box.append(src, ul);
  }

  function compute() {
    readForm(state);
    state.log = $('log').checked;
    clearErrors();
    const scenario = scenarioOf(state);
    let prediction;
    try {
      prediction = engine.predict(scenario);
    } catch (e) {
      const msg = errorText(e);
      if (!showError(msg, state)) notice(msg, 'error');
      $('results').classList.add('stale');
      $('status').textContent = 'Fix the marked field: the results below are from the last valid input.';
      return;
    }
    if (!$('notice').classList.contains('error') || last) notice('');
    $('results').classList.remove('stale');
    $('status').textContent = '';
    last = { scenario, prediction };
    renderMain($('table-main'), prediction);
    renderSummary($('summary'), prediction);
    renderBreakdown($('table-breakdown'), prediction);
    charts.update(scenario, state.log);
    sizeIt(scenario);
    writeLink();
    document.body.dataset.computed = String(Number(document.body.dataset.computed || 0) + 1);
  }

  // --- sizing ---
  buildSizePanel($('size-panel'), presets, state.sizing);
  let sized = null;
  // The answers come from a worker (a sizing walk can take a while for long
  // missions); an edit while one is running cancels it.
  const sizer = new Runner(newWorker);
  let sizeToken = 0;
  let sizing = false;
  async function sizeIt(scenario) {
    state.sizing = readSizing();
    const req = requirementOf(state.sizing);
    const status = $('size-status');
    const chosen = state.sizing.cmp.slice(0, 4)
      .map((id) => (id === ENTERED ? { id, name: 'As entered' } : presets.find((p) => p.id === id))).filter(Boolean);
    const inputs = [{ ...scenario, requirement: req }, ...chosen.filter((p) => p.id !== ENTERED).map((p) => ({ ...withSensor(scenario, p), requirement: req }))];
    const token = ++sizeToken;
    let results;
    try {
      if (sizing) sizer.cancel();
      sizing = true;
      status.textContent = 'Sizing…';
      results = await sizer.size(inputs);
    } catch (e) {
      if (token === sizeToken) {
        sizing = false;
        status.textContent = errorText(e);
        $('size-answers').replaceChildren();
        sized = null;
      }
      return;
    }
    if (token !== sizeToken) return;
    sizing = false;
    status.textContent = '';
    const [sz, ...others] = results;
    const T = scenario.duration;
    const tUnit = $('unit-T');
    renderAnswers($('size-answers'), answerLines(sz, `${state.values.T} ${tUnit.options[tUnit.selectedIndex].text}`));
    let k = 0;
    const rows = chosen.map((p) => ({ id: p.id, name: p.name, sz: p.id === ENTERED ? sz : others[k++] }));
    renderCompare($('size-compare-table'), rows);
    status.textContent = state.sizing.cmp.length > 4 ? 'The comparison shows the first four presets.' : '';
    const budget = req.position;
    const cap = sz.rate.max_rate;
    const w0 = Math.max(cap * 1e-4, 1e-6);
    // The charts, one a task, each after a frame (see afterFrame).
    const later = async () => {
      await afterFrame();
      return token === sizeToken;
    };
    try {
      if (!await later()) return;
      // Error at T against the rate (log axis), and against mission time.
      // By source: where the modulated bias gives way to what rotation leaves.
      const rate = engine.rateSources(scenario, `${w0}:${cap}:600`);
      const fixedS = sz.errors.fixed.position;
      const c1 = $('size-rate');
      const marker = sz.rate.omega ? Math.abs(sz.rate.omega) : undefined;
      const ws = Array.from(rate.omega, Math.abs);
      const parts = [['total', 'rotating, all sources', '#1b9e77'], ['bias', 'bias', '#d95f02'], ['scale_factor', 'scale factor', '#e7298a'],
        ['misalignment', 'non-orthogonality', '#66a61e'], ['angle_error', 'angle error', '#a6761d']];
      const rateSpec = {
        title: 'Position error at T against rotation rate', x_desc: 'ω (rad/s)', y_desc: '|S|ₕ at T (m)', x_log: true,
        lines: [...parts.filter(([key]) => rate.position[key].some((v) => v > 0))
          .map(([key, label, color]) => ({ label, color, x: ws, y: Array.from(rate.position[key]) })),
        { label: 'fixed', color: '#7570b3', x: [w0, cap], y: [fixedS, fixedS] }],
        budget, marker,
      };
      engine.drawXy(c1, { ...rateSpec, scale: fit(c1) });
      drawn(c1);
      if (!await later()) return;
      const w = Math.abs(scenario.omega);
      const tMax = Math.max(2 * T, (sz.duration.rotating.duration || 0) * 1.2);
      const time = engine.sweep(scenario, `${w}:${w}:1:lin`, `0:${tMax}:600`);
      const c2 = $('size-time');
      const tu = displayUnit('time', tMax);
      const ts = Array.from(time.duration, (t) => t / tu.si);
      const timeSpec = {
        title: 'Position error against mission time', x_desc: `T (${tu.unit})`, y_desc: '|S|ₕ (m)', x_log: false,
        lines: [{ label: `rotating at ${w.toPrecision(3)} rad/s`, color: '#1b9e77', x: ts, y: Array.from(time.position) },
          { label: 'fixed', color: '#7570b3', x: ts, y: Array.from(time.fixed.position) }],
        budget, marker: sz.duration.rotating.duration ? sz.duration.rotating.duration / tu.si : undefined,
      };
      engine.drawXy(c2, { ...timeSpec, scale: fit(c2) });
      drawn(c2);
      if (!await later()) return;
      const c3 = $('size-heat');
      const heatArgs = [`${w0}:${cap}:200`, `${T / 10}:${2 * T}:200`, { position: true, budget }];
      const t0 = performance.now();
      engine.drawHeatmap(c3, scenario, heatArgs[0], heatArgs[1], { ...heatArgs[2], scale: fit(c3) });
      c3.dataset.ms = String(performance.now() - t0);
      [c3.dataset.omega, c3.dataset.duration] = heatArgs;
      drawn(c3);
      sized = { scenario, requirement: req, sizing: sz, axes: heatArgs.slice(0, 2) };
      svgs.set('size-rate', () => engine.xySvg({ ...rateSpec, scale: 1 }, 1000, 500));
      svgs.set('size-time', () => engine.xySvg({ ...timeSpec, scale: 1 }, 1000, 500));
      svgs.set('size-heat', () => engine.heatmapSvg(scenario, heatArgs[0], heatArgs[1], { ...heatArgs[2], scale: 1 }, 1000, 500));
      sized.compare = rows.map((r) => ({ id: r.id, name: r.name, sizing: r.sz }));
      const c4 = $('size-compare-chart');
      if (rows.length > 0) {
        if (!await later()) return;
        const bars = {
          title: 'Position error at T by sensor', quantity: 'position', budget, series: ['fixed', 'rotating'],
          labels: rows.map((r) => (r.id === ENTERED ? 'as entered' : r.id)),
          values: rows.flatMap((r) => [r.sz.errors.fixed.position, r.sz.errors.rotating.position]),
        };
        engine.drawBars(c4, { ...bars, scale: fit(c4) });
        drawn(c4);
        svgs.set('size-compare-chart', () => engine.barsSvg({ ...bars, scale: 1 }, 1000, 500));
      }
    } catch (e) {
      status.textContent = errorText(e);
    }
    document.body.dataset.sized = String(Number(document.body.dataset.sized || 0) + 1);
  }
  $('size-panel').addEventListener('input', () => schedule());
  $('size-panel').addEventListener('change', () => schedule());
  $('size-compare').addEventListener('change', () => schedule());
  $('size-export').addEventListener('click', () => sized && download('rotmod-sizing.json', 'application/json', JSON.stringify({ scenario: sized.scenario, requirement: sized.requirement, sizing: sized.sizing, comparison: sized.compare || [] }, null, 2)));
  $('sweep-export').addEventListener('click', () => {
    if (!sized) return;
    try {
      download('rotmod-sweep.csv', 'text/csv', engine.sweepCsv(sized.scenario, ...sized.axes));
    } catch (e) {
      notice(errorText(e), 'error');
    }
  });

  function writeLink() {
    state.sim = simSettings();
    history.replaceState(null, '', `${window.location.pathname}${window.location.search}#${toLink(state)}`);
  }

  let timer = 0;
  function schedule() {
    clearTimeout(timer);
    timer = setTimeout(compute, DEBOUNCE_MS);
  }

  function onChange(kind, which) {
    if (kind === 'unit') {
      readForm(state);
      convertGroup(state, which, $(`unit-${which}`).value);
      writeForm(state);
      compute();
      return;
    }
    if (kind === 'value' && presetSelect.value !== '') {
      presetSelect.value = '';
      state.preset = '';
      showPreset();
    }
    schedule();
  }

  presetSelect.addEventListener('change', () => {
    const p = presets.find((x) => x.id === presetSelect.value);
    state.preset = presetSelect.value;
    if (p) {
      readForm(state);
      if (p.id === 'paper-table2') Object.assign(state, { units: defaultState().units, model: 'complete' });
      applyPreset(state, p);
      writeForm(state);
      applyNoisePreset(p.fields);
    }
    showPreset();
    compute();
  });
  $('log').addEventListener('change', compute);

  $('copy-link').addEventListener('click', async () => {
    const url = window.location.href;
    try {
      await navigator.clipboard.writeText(url);
      $('link-status').textContent = 'Link copied.';
    } catch {
      $('link-status').textContent = `Copy this link: ${url}`;
    }
  });
  $('export-json').addEventListener('click', () => last && download('rotmod-results.json', 'application/json', resultsJson(last.scenario, last.prediction)));
  $('export-csv').addEventListener('click', () => last && download('rotmod-results.csv', 'text/csv', resultsCsv(last.prediction)));
  $('export-curves').addEventListener('click', () => last && download('rotmod-curves.csv', 'text/csv', curvesCsv(engine, last.scenario)));
  for (const c of CHARTS) svgs.set(c.id, () => last && chartSvg(engine, last.scenario, c.id, state.log));

  // --- simulation panel ---
  buildPanel($('sim-panel'));
  const fillScheme = () => {
    const omega = Number(scenarioOf(state).omega) || 0.63;
    $('sim-scheme').value = JSON.stringify(SCHEMES[$('sim-scheme-preset').value].make(omega));
  };
  $('sim-scheme-preset').addEventListener('change', fillScheme);
  fillScheme();
  if (link.params) {
    const sim = simFromLink(link.params);
    if (sim.error) notice(`This link could not be read (${sim.error}); showing the default simulation settings.`, 'error');
    else if (sim.sim) applySimSettings(sim.sim);
  }
  // The panel's settings go in the permalink as they are edited.
  $('sim-panel').addEventListener('input', writeLink);
  $('sim-panel').addEventListener('change', writeLink);
  const runner = new Runner(newWorker);
  let simResult = null;
  let simScenario = null;
  let simRef = null;
  // One chart a task, each after a frame (as the calculator's); a newer
  // call supersedes an older one still drawing.
  let simDrawing = 0;
  const drawSim = async () => {
    if (!simResult) return;
    const generation = ++simDrawing;
    const axis = Number($('sim-axis').value);
    const sim = simScenario.simulation;
    const how = { continuous: sim.rotation.kind === 'continuous', beside: $('sim-refs').checked };
    for (const q of ['position', 'velocity']) {
      await afterFrame();
      if (generation !== simDrawing) return;
      const canvas = $(`sim-chart-${q}`);
      const dpr = fit(canvas);
      const title = `${q === 'position' ? 'Position' : 'Velocity'} error, ${simResult.single ? 'one sample path' : `${sim.runs} runs`}`;
      const spec = { title, quantity: q, duration: simScenario.duration, log: $('sim-log').checked, lines: linesFor(simResult, simRef, q, axis, how) };
      try {
        engine.drawLines(canvas, { ...spec, scale: dpr });
        drawn(canvas);
        svgs.set(canvas.id, () => engine.linesSvg({ ...spec, scale: 1 }, 1000, 500));
      } catch (e) {
        $('sim-status').textContent = errorText(e);
      }
    }
  };
  $('sim-export').addEventListener('click', () => simScenario && download('rotmod-simulation.json', 'application/json', JSON.stringify(simScenario, null, 2)));
  for (const id of ['sim-refs', 'sim-log']) {
    $(id).addEventListener('change', () => {
      drawSim();
      writeLink();
    });
  }
  $('sim-axis').addEventListener('change', drawSim);
  $('sim-run').addEventListener('click', async () => {
    readForm(state);
    const input = { ...scenarioOf(state), simulation: simulationOf() };
    $('sim-run').disabled = true;
    $('sim-cancel').disabled = false;
    $('sim-progress').value = 0;
    $('sim-status').textContent = 'Running…';
    const t0 = performance.now();
    try {
      simResult = await runner.run(input, (f) => { $('sim-progress').value = f; });
      simScenario = input;
      // The closed form beside the run: at the scheme's rate when it turns
      // continuously, else at the calculator's ω; and the fixed platform.
      const { simulation: sim, ...scenario } = input;
      const omega = sim.rotation.kind === 'continuous' ? sim.rotation.rate : scenario.omega;
      simRef = { omega, prediction: engine.predict({ ...scenario, omega }), curves: engine.curves({ ...scenario, omega }, 2001) };
      $('sim-progress').value = 1;
      $('sim-status').textContent = `Done in ${((performance.now() - t0) / 1000).toFixed(1)} s.`;
      const runs = simResult.single ? 'one run' : `${sim.runs} runs (mean ± σ)`;
      renderSimTable($('sim-table'), simResult, simRef, `${schemeWords(sim.rotation)}, ${runs}`);
      $('sim-out').hidden = false;
      drawSim();
      document.body.dataset.simulated = String(Number(document.body.dataset.simulated || 0) + 1);
    } catch (e) {
      if ($('sim-status').textContent !== 'Cancelled.') $('sim-status').textContent = errorText(e);
    } finally {
      $('sim-run').disabled = false;
      $('sim-cancel').disabled = true;
    }
  });
  $('sim-compare').addEventListener('click', async () => {
    readForm(state);
    const omega = Number(scenarioOf(state).omega) || 0.63;
    const keys = Object.keys(SCHEMES);
    const sim = { ...simulationOf(), runs: 1, compare: keys.map((k) => SCHEMES[k].make(omega)) };
    const input = { ...scenarioOf(state), simulation: sim };
    $('sim-run').disabled = true;
    $('sim-compare').disabled = true;
    $('sim-cancel').disabled = false;
    $('sim-status').textContent = 'Comparing…';
    try {
      const rows = await runner.compare(input, (f) => { $('sim-progress').value = f; });
      const names = ['Your scheme (editor)', ...keys.map((k) => SCHEMES[k].label)];
      renderCompareTable($('sim-compare-table'), rows, names);
      $('sim-compare-out').hidden = false;
      const canvas = $('sim-compare-chart');
      const dpr = fit(canvas);
      const short = ['yours', ...keys];
      const bars = { title: 'Position error at T by scheme', quantity: 'position', labels: short, values: rows.map((x) => x.horizontal.position) };
      engine.drawBars(canvas, { ...bars, scale: dpr });
      drawn(canvas);
      svgs.set('sim-compare-chart', () => engine.barsSvg({ ...bars, scale: 1 }, 1000, 500));
      $('sim-status').textContent = 'Comparison done.';
      $('sim-progress').value = 1;
    } catch (e) {
      if ($('sim-status').textContent !== 'Cancelled.') $('sim-status').textContent = errorText(e);
    } finally {
      $('sim-run').disabled = false;
      $('sim-compare').disabled = false;
      $('sim-cancel').disabled = true;
    }
  });
  $('sim-cancel').addEventListener('click', () => {
    $('sim-status').textContent = 'Cancelled.';
    $('sim-progress').value = 0;
    runner.cancel();
    $('sim-run').disabled = false;
    $('sim-compare').disabled = false;
    $('sim-cancel').disabled = true;
  });

  renderTable2($('table-2'), engine.table2());
  writeForm(state);
  showPreset();
  compute();
  document.body.dataset.ready = 'true';
}

start();
