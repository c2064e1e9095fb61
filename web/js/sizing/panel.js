// The "Size it" panel: budgets in the user's units (settings.js), the
// library's sizing answers in words (answers.js), its charts and the
// sensor comparison.

/** @typedef {typeof import('../../pkg/rotmod.js')} Engine */
import { $, fit, drawn, afterFrame, errorText, count, notice } from '../dom.js';
import { download } from '../export.js';
import { Runner } from '../runner.js';
import { formatNumber } from '../units.js';
import { insAnswerLines, answerLines, renderAnswers, schemeLines, renderSchemes, renderCompare } from './answers.js';
import { ENTERED, CONTINUOUS, buildSizePanel, readSizing, schemeMember, requirementOf, hasNoise } from './settings.js';

// The panel's behaviour: answers from a worker (a sizing walk can take a
// while for long missions; an edit while one runs cancels it), then the
// charts, one a task, each after a frame.
export class SizingPanel {
  /** @param {Engine} engine the WASM build (rotmod.d.ts) */
  constructor(engine, presets, sizing, pool, { onChange, svgs, durationText, simulationOf }) {
    this.engine = engine;
    // The simulation panel's settings (SI, the noise as the datasheet states it).
    this.simulationOf = simulationOf;
    this.presets = presets;
    this.svgs = svgs;
    this.durationText = durationText;
    // Sizing gives the cores to a simulation started meanwhile.
    this.sizer = new Runner(pool, { background: true });
    this.token = 0;
    this.running = false;
    this.sized = null;
    // The heat map's cells, kept in WASM (`SizingHeatmap`) for redraws.
    this.heat = null;
    // The permalink's sizing entries: kept up to date in place.
    this.settings = sizing;
    this.schemes = engine.schemePresets(0.63);
    buildSizePanel($('size-panel'), presets, sizing, this.schemes);
    $('size-panel').addEventListener('input', onChange);
    $('size-panel').addEventListener('change', onChange);
    $('size-compare').addEventListener('change', onChange);
    $('size-export').addEventListener('click', () => this.sized && download('rotmod-sizing.json', 'application/json', JSON.stringify(this.sized.export, null, 2)));
    $('sweep-export').addEventListener('click', () => {
      if (!this.sized) return;
      try {
        const { scenario, axes } = this.sized;
        download('rotmod-sweep.csv', 'text/csv', engine.sweepCsv(scenario, axes.omega, axes.duration));
      } catch (e) {
        notice(errorText(e), 'error');
      }
    });
  }

  // Sizes `scenario` (SI) against the panel's budgets.
  async update(scenario) {
    // A panel the embed view leaves out sizes nothing.
    if ($('sizing').hidden) return;
    Object.assign(this.settings, readSizing());
    const ins = 'ins' in scenario;
    const peakReq = requirementOf(this.settings, ins);
    // The scheme sized goes with every sizing input on the INS model.
    const member = ins ? schemeMember(this.settings.scheme) : {};
    // A statistic other than the peak sizes the entered sensor with the
    // simulation panel's noise, and the figures as 1σ random constants
    // when chosen (on CEP50 unless R95 is); the comparison and the
    // schemes' table judge the fixed errors alone.
    const sigma = ins && this.settings.signs === 'sigma';
    const stat = sigma && this.settings.stat === 'peak' ? 'cep50' : this.settings.stat;
    const sim = ins && stat !== 'peak' && this.simulationOf ? this.simulationOf() : null;
    const noisy = sim !== null && hasNoise(sim.noise.datasheet);
    const judged = noisy || sigma;
    const req = judged ? { ...peakReq, statistic: stat, ...(sigma ? { signs: 'as_entered' } : {}) } : peakReq;
    const simulation = { ...(member.simulation ?? {}), ...(noisy ? { noise: sim.noise, sample_rate: sim.sample_rate } : {}) };
    const input = judged
      ? { ...(sigma ? this.engine.asRandomConstants(scenario) : scenario), requirement: req, ...(Object.keys(simulation).length > 0 ? { simulation } : {}) }
      : { ...scenario, requirement: req, ...member };
    const status = $('size-status');
    const chosen = this.settings.cmp.slice(0, 4)
      .map((id) => (id === ENTERED ? { id, name: 'As entered' } : this.presets.find((p) => p.id === id))).filter(Boolean)
      // On the INS model a preset without gyro figures is compared on its accelerometers alone (the library's rule).
      .map((p) => ('ins' in scenario && p.fields && p.fields.gyro === null ? { ...p, name: `${p.name} — accelerometers only (no gyro figures)` } : p));
    const token = ++this.token;
    const schemes = ins ? this.schemes.map((p) => ({ ...scenario, requirement: peakReq, simulation: { rotation: { preset: p.id } } })) : [];
    let results;
    try {
      const compared = chosen.filter((p) => p.id !== ENTERED).map((p) => ({ ...this.engine.withPreset(scenario, p.id), requirement: peakReq, ...member }));
      if (this.running) this.sizer.cancel();
      this.running = true;
      status.textContent = 'Sizing…';
      // The last answers and charts stay, dimmed, until the new ones come.
      $('sizing').classList.add('stale');
      // The statistic's band of rates on another worker, beside the answers.
      results = await this.sizer.size([input], [], compared, judged ? [input] : []);
    } catch (e) {
      if (token === this.token) {
        this.running = false;
        $('sizing').classList.remove('stale');
        status.textContent = errorText(e);
        $('size-answers').replaceChildren();
        this.sized = null;
      }
      return;
    }
    if (token !== this.token) return;
    this.running = false;
    $('sizing').classList.remove('stale');
    const [sz] = results.answers;
    if (sz.statistic && judged) sz.statistic.rate = results.rates[0];
    const others = results.compared;
    $('size-hint').textContent = sz.model === 'ins'
      ? 'Horizontal budgets over the mission (norms of north and east) for the scenario above, on the INS model chosen in the calculator (its gyros and alignment). Leave a budget empty to ignore it.'
      : 'Horizontal budgets over the mission (norms of x and z) for the scenario above, on the open-loop model. Leave a budget empty to ignore it.';
    // The rotating answers name the motion they are for, so a rate band
    // beside them never seems to contradict them.
    const sized = ins && this.settings.scheme !== CONTINUOUS ? this.schemes.find((p) => p.id === this.settings.scheme) : null;
    const ctx = { rotating: sized ? `rotating (${sized.label})` : `rotating at the entered ${formatNumber(Math.abs(scenario.omega), 3)} rad/s` };
    renderAnswers($('size-answers'), sz.model === 'ins' ? insAnswerLines(sz, this.durationText(), ctx) : answerLines(sz, this.durationText(), ctx));
    let k = 0;
    const rows = chosen.map((p) => ({ id: p.id, name: p.name, sz: p.id === ENTERED ? sz : others[k++] }));
    renderCompare($('size-compare-table'), rows);
    $('size-schemes').hidden = !ins;
    if (ins) {
      $('size-schemes-summary').textContent = 'Setting each scheme against the budget…';
      renderSchemes($('size-schemes-table'), []);
    }
    const notes = [];
    if (this.settings.cmp.length > 4) notes.push('The comparison shows the first four presets.');
    if (ins && this.settings.stat !== 'peak' && !judged) notes.push('The budget is judged on the fixed errors’ peak: enter noise figures in the simulation panel for CEP50 or R95.');
    if (sigma) notes.push(`The figures are 1σ random constants, judged on ${stat === 'r95' ? 'R95' : 'CEP50'}; the comparison and the schemes’ table take them as ± tolerances.`);
    if (ins && this.settings.scheme !== CONTINUOUS) notes.push('The rate chart and the heat map draw continuous rotation; the answers, the time chart and the sensor bars are for the scheme chosen.');
    status.textContent = notes.join(' ');
    const later = async () => {
      await afterFrame();
      return token === this.token;
    };
    const e = this.engine;
    // The band's ends on the rate chart, which draws continuous rotation:
    // a scheme's band is another's.
    const rate = { marker: sz.rate.omega || undefined, band: (!ins || this.settings.scheme === CONTINUOUS) && sz.rate.band ? sz.rate.band : undefined };
    const time = { marker: sz.duration.rotating.duration || undefined };
    const sensors = { sensors: rows.map((r) => r.id) };
    try {
      if (!await later()) return;
      const c1 = $('size-rate');
      e.drawSizingRate(c1, input, { ...rate, scale: fit(c1) });
      drawn(c1);
      if (!await later()) return;
      const c2 = $('size-time');
      e.drawSizingTime(c2, input, { ...time, scale: fit(c2) });
      drawn(c2);
      if (!await later()) return;
      const c3 = $('size-heat');
      const t0 = performance.now();
      // The cells the worker computed, kept in WASM for redraws and exports.
      this.svgs.delete('size-heat');
      this.heat?.free();
      const heat = new e.SizingHeatmap(input, results.grid);
      this.heat = heat;
      const axes = heat.draw(c3, fit(c3));
      c3.dataset.ms = String(performance.now() - t0);
      [c3.dataset.omega, c3.dataset.duration] = [axes.omega, axes.duration];
      drawn(c3);
      this.sized = { scenario, axes, export: { scenario: sigma ? this.engine.asRandomConstants(scenario) : scenario, requirement: req, sizing: sz, comparison: rows.map((r) => ({ id: r.id, name: r.name, sizing: r.sz })) } };
      this.svgs.set('size-rate', { svg: () => e.sizingRateSvg(input, { ...rate, scale: 1 }, 1000, 500), draw: (c, scale) => e.drawSizingRate(c, input, { ...rate, scale }) });
      this.svgs.set('size-time', { svg: () => e.sizingTimeSvg(input, { ...time, scale: 1 }, 1000, 500), draw: (c, scale) => e.drawSizingTime(c, input, { ...time, scale }) });
      this.svgs.set('size-heat', { svg: () => heat.svg(1000, 500), draw: (c, scale) => heat.draw(c, scale) });
      if (rows.length > 0) {
        if (!await later()) return;
        const c4 = $('size-compare-chart');
        e.drawSensors(c4, input, { ...sensors, scale: fit(c4) });
        drawn(c4);
        this.svgs.set('size-compare-chart', { svg: () => e.sensorsSvg(input, { ...sensors, scale: 1 }, 1000, 500), draw: (c, scale) => e.drawSensors(c, input, { ...sensors, scale }) });
      }
    } catch (err) {
      status.textContent = errorText(err);
    }
    count('sized');
    if (ins) await this.sizeSchemes(token, schemes, req);
  }

  // Every preset scheme against the budget, after the answers and charts
  // (a verdict each, shared over the workers): the table and its sentence.
  async sizeSchemes(token, schemes, req) {
    let out;
    try {
      this.running = true;
      out = await this.sizer.size([], schemes);
    } catch (e) {
      if (token === this.token) {
        this.running = false;
        $('size-schemes-summary').textContent = errorText(e);
      }
      return;
    }
    if (token !== this.token) return;
    this.running = false;
    const srows = this.schemes.map((p, k) => {
      const v = out.schemes[k];
      return { id: p.id, label: p.label, v: v?.out, error: v?.error };
    });
    const budget = req.position !== undefined ? `${this.settings.p} ${this.settings.pu}` : `${this.settings.v} ${this.settings.vu}`;
    $('size-schemes-summary').textContent = schemeLines(srows, budget, this.durationText());
    renderSchemes($('size-schemes-table'), srows);
    count('schemed');
  }
}
