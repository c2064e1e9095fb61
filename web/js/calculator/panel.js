// The calculator: the form (with presets and unit selectors), the library's
// prediction in tables, its charts with the cursor read-out, and the
// results' exports. An edit recomputes after a short pause.

import { defaultState, scenarioOf } from '../state.js';
import { buildForm, writeForm, readForm, convertGroup, clearErrors, showError, applyPreset } from './form.js';
import { renderMain, renderSummary, renderBreakdown } from './results.js';
import { Charts, CHARTS } from './charts.js';
import { $, notice, errorText, count } from '../dom.js';
import { download, resultsJson } from '../export.js';

const DEBOUNCE_MS = 120;

export class Calculator {
  // `onComputed(scenario)` after every valid computation; `onPreset(preset)`
  // when a preset is chosen; `svgs` takes each chart's SVG export.
  constructor(engine, presets, state, { onComputed, onPreset, svgs }) {
    this.engine = engine;
    this.presets = presets;
    this.state = state;
    this.onComputed = onComputed;
    this.last = null;
    this.timer = 0;
    buildForm($('form'), (kind, which) => this.edited(kind, which));
    const select = $('preset');
    for (const p of presets) {
      const o = document.createElement('option');
      o.value = p.id;
      o.textContent = p.name;
      select.append(o);
    }
    select.value = state.preset;
    $('log').checked = state.log;
    this.charts = new Charts(engine, $('readout'), $('cursor'), (e) => notice(errorText(e), 'error'));
    select.addEventListener('change', () => {
      const p = presets.find((x) => x.id === select.value);
      state.preset = select.value;
      if (p) {
        readForm(state);
        if (p.id === 'paper-table2') Object.assign(state, { units: defaultState().units, model: 'complete' });
        applyPreset(state, p);
        writeForm(state);
        onPreset(p);
      }
      this.showPreset();
      this.compute();
    });
    $('log').addEventListener('change', () => this.compute());
    const last = () => this.last;
    $('export-json').addEventListener('click', () => last() && download('rotmod-results.json', 'application/json', resultsJson(last().scenario, last().prediction)));
    $('export-csv').addEventListener('click', () => last() && download('rotmod-results.csv', 'text/csv', engine.predictionCsv(last().scenario)));
    $('export-curves').addEventListener('click', () => last() && download('rotmod-curves.csv', 'text/csv', engine.curvesCsv(last().scenario)));
    for (const c of CHARTS) svgs.set(c.id, () => this.charts.svg(c.id));
    writeForm(state);
    this.showPreset();
  }

  // The scenario in SI, as the form now reads.
  scenario() {
    readForm(this.state);
    return scenarioOf(this.state);
  }

  // What the duration field says, as typed ("2 h").
  durationText() {
    const unit = $('unit-T');
    return `${this.state.values.T} ${unit.options[unit.selectedIndex].text}`;
  }

  schedule() {
    clearTimeout(this.timer);
    this.timer = setTimeout(() => this.compute(), DEBOUNCE_MS);
  }

  edited(kind, which) {
    const state = this.state;
    if (kind === 'unit') {
      readForm(state);
      convertGroup(state, which, $(`unit-${which}`).value);
      writeForm(state);
      this.compute();
      return;
    }
    if (kind === 'value' && $('preset').value !== '') {
      $('preset').value = '';
      state.preset = '';
      this.showPreset();
    }
    this.schedule();
  }

  showPreset() {
    const p = this.presets.find((x) => x.id === $('preset').value);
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

  compute() {
    const state = this.state;
    readForm(state);
    state.log = $('log').checked;
    clearErrors();
    const scenario = scenarioOf(state);
    let prediction;
    try {
      prediction = this.engine.predict(scenario);
    } catch (e) {
      const msg = errorText(e);
      if (!showError(msg, state)) notice(msg, 'error');
      $('results').classList.add('stale');
      $('status').textContent = 'Fix the marked field: the results below are from the last valid input.';
      return;
    }
    if (!$('notice').classList.contains('error') || this.last) notice('');
    $('results').classList.remove('stale');
    $('status').textContent = '';
    this.last = { scenario, prediction };
    renderMain($('table-main'), prediction);
    renderSummary($('summary'), prediction);
    renderBreakdown($('table-breakdown'), prediction);
    this.charts.update(scenario, state.log);
    this.onComputed(scenario);
    count('computed');
  }
}
