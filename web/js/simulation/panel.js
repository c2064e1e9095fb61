// The simulation panel: settings in datasheet units (settings.js), runs in
// Web Workers (runner.js) with a progress bar and Cancel, then the
// library's results in tables (tables.js) and the library's charts. The
// main thread only converts units, posts messages and asks for charts by
// name.

/** @typedef {typeof import('../../pkg/rotmod.js')} Engine */
import { $, el, fit, drawn, afterFrame, errorText, count } from '../dom.js';
import { download } from '../export.js';
import { Runner, shares } from '../runner.js';
import { TimeZoom } from '../zoom.js';
import { buildPanel, comparedIds, showModel, simulationOf } from './settings.js';
import { renderAccuracyTable, renderCompareTable, schemeWords, renderSimTable, renderInsSimTable, renderInsCompareTable, compareSummary, compareWarnings, showWarnings } from './tables.js';
import { LONG_JOB_S, seconds, Timing, SURE_WORDS, kindOf, probeOf } from './timing.js';

// The panel's behaviour: Run, Compare schemes, Cancel, the charts and the
// export. `scenarioOf()` gives the calculator's scenario (SI); `onSettings`
// is called when a setting the permalink keeps has changed.
// What `timed` gives when the job was cancelled while its probe ran.
const CANCELLED = Symbol('cancelled');

export class SimulationPanel {
  /** @param {Engine} engine the WASM build (rotmod.d.ts) */
  constructor(engine, pool, { scenarioOf, budgetOf, onSettings, svgs }) {
    this.engine = engine;
    this.scenarioOf = scenarioOf;
    this.budgetOf = budgetOf;
    this.svgs = svgs;
    this.runner = new Runner(pool, { grain: engine.runGrain() });
    this.result = null;
    this.chart = null;
    this.input = null;
    this.drawing = 0;
    this.timing = new Timing();
    // The short probes that time a kind of job before its first estimate
    // (their own runner, so a cancel of theirs spares the job's), by kind.
    this.probes = new Runner(pool, { grain: engine.runGrain() });
    this.probing = new Map();
    this.probeStops = new Set();
    // Probes run one after another: two at once would time each other.
    this.probeChain = Promise.resolve();
    this.cancels = 0;
    buildPanel($('sim-panel'), engine.schemePresets(0.63));
    // Each chart's time zoom; a zoom redraws that chart alone.
    this.zooms = new Map(['position', 'velocity'].map((q) => [q, new TimeZoom($(`sim-chart-${q}`), `simulated ${q} chart`, () => this.drawOne(q))]));
    $('sim-scheme-preset').addEventListener('change', () => {
      this.schemeNote('');
      this.fillScheme();
    });
    this.fillScheme();
    this.showModel();
    $('sim-panel').addEventListener('input', onSettings);
    $('sim-panel').addEventListener('change', onSettings);
    // The estimate once typing pauses (it parses and checks the whole input).
    const estimateSoon = () => {
      clearTimeout(this.estimateTimer);
      this.estimateTimer = setTimeout(() => this.estimate(), 150);
    };
    $('sim-panel').addEventListener('input', estimateSoon);
    $('sim-panel').addEventListener('change', estimateSoon);
    $('sim-export').addEventListener('click', () => this.input && download('rotmod-simulation.json', 'application/json', JSON.stringify(this.input, null, 2)));
    // `rotmod simulate --format csv` of what was run (the library writes it).
    $('sim-export-csv').addEventListener('click', () => this.csv(this.input, this.result?.single ?? this.result?.stats, null, 'rotmod-simulation.csv'));
    $('sim-compare-csv').addEventListener('click', () => this.compared && this.csv(this.compared.input, null, this.compared.rows, 'rotmod-comparison.csv'));
    for (const id of ['sim-refs', 'sim-log']) {
      $(id).addEventListener('change', () => {
        this.draw();
        onSettings();
      });
    }
    $('sim-axis').addEventListener('change', () => this.draw());
    $('sim-run').addEventListener('click', () => this.run());
    $('sim-compare').addEventListener('click', () => this.compare());
    $('sim-cancel').addEventListener('click', () => this.cancel());
  }

  // A note beside the scheme editor ('' hides it): why the scheme opened as a custom one.
  schemeNote(text) {
    $('sim-scheme-note').textContent = text;
    $('sim-scheme-note').hidden = text === '';
  }

  // The library's schemes at the calculator's ω (0.63 rad/s when it has none).
  schemes() {
    return this.engine.schemePresets(Number(this.scenarioOf().omega) || 0.63);
  }

  // The presets the comparison runs beside the editor's scheme.
  comparedSchemes() {
    const ids = new Set(comparedIds());
    return this.schemes().filter((s) => ids.has(s.id));
  }

  // The editor gets the chosen preset at the calculator's ω now; `filled`
  // remembers it, so an editor the user has not touched follows ω.
  fillScheme() {
    const s = this.schemes().find((x) => x.id === $('sim-scheme-preset').value);
    if (!s) return;
    $('sim-scheme').value = JSON.stringify(s.scheme);
    this.filled = $('sim-scheme').value;
  }

  // The calculator changed: a preset scheme still as filled follows its ω
  // (a scheme edited by hand, or read from a link, stays as it is), and the
  // panel shows the navigation model's settings.
  follow() {
    if (this.filled !== undefined && $('sim-scheme').value === this.filled) this.fillScheme();
    this.showModel();
    this.estimate();
  }

  // Whether the calculator's navigation model is the INS model.
  ins() {
    return 'ins' in this.scenarioOf();
  }

  // The settings and chart choices of the navigation model chosen.
  showModel() {
    const ins = this.ins();
    if (ins === this.shownIns) return;
    this.shownIns = ins;
    showModel(ins);
    const axis = $('sim-axis');
    const keep = axis.value;
    axis.replaceChildren(...(ins ? [['0', 'north'], ['1', 'east']] : [['0', 'x'], ['2', 'z'], ['1', 'y']]).map(([v, t]) => el('option', { value: v }, t)));
    if ([...axis.options].some((o) => o.value === keep)) axis.value = keep;
    $('sim-chart-velocity').setAttribute('aria-label', ins ? 'Simulated heading error over time' : 'Simulated velocity error over time');
    $('sim-refs-what').textContent = ins ? 'the exact INS response' : 'closed form';
  }

  // The input a run or comparison of the panel's settings takes: the
  // calculator's scenario (with `ins` for the INS model) and `simulation`.
  inputOf(extra = {}) {
    const scenario = this.scenarioOf();
    return { ...scenario, simulation: { ...simulationOf('ins' in scenario), ...extra } };
  }

  csv(input, result, rows, name) {
    if (!input) return;
    try {
      download(name, 'text/csv', this.engine.simulationCsv(input, result ?? null, rows ?? null));
    } catch (e) {
      $('sim-status').textContent = errorText(e);
    }
  }

  // Workers a run (`which` 'run') or a comparison of `input` uses (the runner's rules).
  workersFor(input, which = 'run') {
    const cores = this.runner.cores();
    if (which === 'compare') return Math.max(1, Math.min(cores, 1 + (input.simulation.compare?.length ?? 0)));
    // A Monte Carlo's shares start on multiples of the grain: few runs take fewer workers.
    return input.simulation.runs > 1 ? shares(input.simulation.runs, cores, this.engine.runGrain()).length : 1;
  }

  // What `input`'s run or comparison would take: {kind, workers, steps,
  // t (s), how it was timed}; null when the library refuses it.
  plan(input, which) {
    let work;
    try {
      work = this.engine.simulationWork(input);
    } catch {
      return null;
    }
    const kind = kindOf(input, work.noisy, which);
    const workers = this.workersFor(input, which);
    return { kind, workers, steps: work[which], ...this.timing.estimate(kind, work[which], workers) };
  }

  // Times a short probe of `input`'s run or comparison (`probeOf`) in the
  // probes' own workers, once per kind of job; resolves once timed (a
  // refused or cancelled probe leaves the guess).
  calibrate(input, which) {
    const p = this.plan(input, which);
    if (!p) return Promise.resolve();
    const key = `${p.kind} / ${p.workers}`;
    if (this.probing.has(key)) return this.probing.get(key);
    // The probe and the same at a quarter of its length: their difference
    // is the steps' time, the rest the job's fixed cost. The short one runs
    // once untimed first, so that what a first call costs (tiering up,
    // the workers' start) lands on neither.
    const probe = probeOf(input, Timing.probeSteps(p.workers), (x) => this.work(x, which));
    const half = { ...probe, duration: probe.duration / 4 };
    const cancelled = new Promise((stop) => this.probeStops.add(stop));
    const timed = this.probeChain.then(async () => {
      const time = async (x) => {
        const t0 = performance.now();
        await (which === 'run' ? this.probes.run(x, () => {}) : this.probes.compare(x, () => {}));
        return { steps: this.work(x, which), elapsed: (performance.now() - t0) / 1000 };
      };
      try {
        await time(half);
        const short = await time(half);
        const long = await time(probe);
        this.timing.fit(p.kind, p.workers, long, short);
      } catch {
        // The guess stands.
      }
    });
    this.probeChain = timed;
    const job = Promise.race([timed, cancelled]);
    this.probing.set(key, job);
    return job;
  }

  // Before Run or Compare: the estimate, probed first when this kind of
  // job has not been timed here and the guess is long enough to matter;
  // null when the library refuses the job (running it then says why),
  // CANCELLED when cancelled meanwhile.
  async timed(input, which) {
    let p = this.plan(input, which);
    if (p && this.timing.wantsProbe(p.kind, p.workers, p.t)) {
      const cancels = this.cancels;
      this.busy(true);
      $('sim-status').textContent = 'Timing a short probe of this job on this machine first…';
      await this.calibrate(input, which);
      this.busy(false);
      if (cancels !== this.cancels) return CANCELLED;
      this.estimate();
      p = this.plan(input, which);
    }
    return p;
  }

  // The time the settings would take, before Run: the library's count of
  // steps at the speed this page measured for that kind of job (probed
  // in the background when the guess is long), and how sure that is.
  estimate() {
    const out = $('sim-estimate');
    let input;
    try {
      input = this.inputOf({ compare: this.comparedSchemes().map((s) => s.scheme) });
    } catch {
      out.textContent = '';
      return;
    }
    // Without anything random, Run makes one run (see `run`).
    const once = input.simulation.runs > 1 && !this.noisy(input);
    if (once) input = { ...input, simulation: { ...input.simulation, runs: 1 } };
    const [run, compare] = ['run', 'compare'].map((which) => {
      const p = this.plan(input, which);
      if (p && !this.running && this.timing.wantsProbe(p.kind, p.workers, p.t)) {
        this.calibrate(input, which).then(() => this.timing.known(p.kind, p.workers) && this.estimate());
      }
      return p;
    });
    if (!run || !compare) {
      out.textContent = '';
      return;
    }
    out.textContent = `Run: ${seconds(run.t)} (${SURE_WORDS[run.how]})${once ? ', one run: nothing random to sample' : ''}; Compare schemes: ${seconds(compare.t)} (${SURE_WORDS[compare.how]}).`;
    Object.assign(out.dataset, { run: String(run.steps), seconds: String(run.t), how: run.how, compareSeconds: String(compare.t), compareHow: compare.how });
  }

  busy(running) {
    this.running = running;
    $('sim-run').disabled = running;
    $('sim-compare').disabled = running;
    $('sim-cancel').disabled = !running;
  }

  // One chart a task, each after a frame (as the calculator's); a newer
  // call supersedes an older one still drawing.
  async draw() {
    if (!this.result) return;
    const generation = ++this.drawing;
    for (const q of ['position', 'velocity']) {
      await afterFrame();
      if (generation !== this.drawing) return;
      this.drawOne(q);
    }
  }

  drawOne(q) {
    const canvas = $(`sim-chart-${q}`);
    const zoom = this.zooms.get(q);
    const { input, chart } = this;
    if (!chart) return;
    const common = { axis: Number($('sim-axis').value), log: $('sim-log').checked, beside: $('sim-refs').checked, window: zoom.window };
    // The INS model's charts: position (north or east) and heading.
    const what = 'ins' in input ? { shown: q === 'position' ? 'position' : 'heading' } : { quantity: q };
    const options = (scale) => ({ ...what, ...common, scale });
    const svgOptions = options(1);
    try {
      const dpr = fit(canvas);
      zoom.drawnWith(chart.draw(canvas, options(dpr)), dpr, input.duration);
      drawn(canvas);
      // The export asks the chart of the latest run (an older one is freed).
      this.svgs.set(canvas.id, { svg: () => this.chart.svg(svgOptions, 1000, 500), draw: (c, scale) => this.chart.draw(c, options(scale)) });
    } catch (e) {
      $('sim-status').textContent = errorText(e);
    }
  }

  // Steps of `input`'s run or comparison, or 0 when the library refuses it
  // (the run then reports why).
  work(input, which) {
    try {
      return this.engine.simulationWork(input)[which];
    } catch {
      return 0;
    }
  }

  progress(f) {
    $('sim-progress').value = f;
    $('sim-status').textContent = `Running… ${this.timing.during(f)}`;
  }

  // A job estimated over a minute starts on the second press of its
  // button with the same settings; the first says how long it would take.
  confirmed(which, input, { steps, t }) {
    const key = `${which} ${JSON.stringify(input)}`;
    if (t <= LONG_JOB_S || this.asked === key) {
      this.asked = null;
      return true;
    }
    this.asked = key;
    const button = which === 'run' ? 'Run' : 'Compare schemes';
    $('sim-status').textContent = `This takes ${seconds(t)} (${(steps / 1e6).toPrecision(3)} M steps): press ${button} again to start.`;
    return false;
  }

  // Whether `input` samples anything random (the library's rule), true
  // when the library refuses it (the run then reports why).
  noisy(input) {
    try {
      return this.engine.simulationWork(input).noisy;
    } catch {
      return true;
    }
  }

  async run() {
    let input = this.inputOf();
    // Nothing random: every run of a Monte Carlo would be this one.
    const asked = input.simulation.runs;
    const alone = asked > 1 && !this.noisy(input);
    if (alone) input = { ...input, simulation: { ...input.simulation, runs: 1 } };
    const p = await this.timed(input, 'run');
    if (p === CANCELLED || (p && !this.confirmed('run', input, p))) return;
    this.busy(true);
    $('sim-progress').value = 0;
    $('sim-status').textContent = p?.steps ? `Running… ${seconds(p.t)}` : 'Running…';
    if (p) this.timing.start(p.kind, p.workers, p.steps);
    try {
      const result = await this.runner.run(input, (f) => this.progress(f));
      const elapsed = this.timing.done();
      this.estimate();
      [this.result, this.input] = [result, input];
      // The result stays in WASM for its charts: each redraw sends its options alone.
      this.chart?.free();
      this.chart = new this.engine.SimulationChart(input, result);
      for (const z of this.zooms.values()) z.forget();
      // The closed form beside the run: at the scheme's rate when it turns
      // continuously, else at the calculator's ω; and the fixed platform.
      const { simulation: sim, ...scenario } = input;
      const omega = sim.rotation.kind === 'continuous' ? sim.rotation.rate : scenario.omega;
      $('sim-progress').value = 1;
      $('sim-status').textContent = `Done in ${elapsed.toFixed(1)} s.${alone ? ` No noise and no random constant to sample: one run, which each of the ${asked} runs asked would repeat.` : ''}`;
      const how = sim.method === 'grid' ? 'drawn at the output times' : 'sample by sample';
      const runs = result.single ? 'one run' : `${sim.runs} runs ${how} (mean ± σ)`;
      const name = `${schemeWords(sim.rotation)}, ${runs}`;
      if ('ins' in scenario) {
        // The exact INS response at T beside it (one matrix exponential each).
        const at = this.engine.insAt({ ...scenario, omega }, scenario.duration);
        renderInsSimTable($('sim-table'), result, { omega, at, scheme: this.engine.insSchemeExact(input) }, name);
      } else {
        renderSimTable($('sim-table'), result, { omega, prediction: this.engine.predict({ ...scenario, omega }) }, name);
      }
      showWarnings($('sim-warnings'), (result.single ?? result.stats).warnings ?? []);
      $('sim-accuracy').hidden = !result.stats;
      if (result.stats) renderAccuracyTable($('sim-accuracy-table'), result.stats, sim.runs);
      $('sim-out').hidden = false;
      this.draw();
      count('simulated');
    } catch (e) {
      if ($('sim-status').textContent !== 'Cancelled.') $('sim-status').textContent = errorText(e);
    } finally {
      this.busy(false);
    }
  }

  // The ticked preset schemes beside the editor's, on the same sensor and noise:
  // one run each, or the Runs given each (a Monte Carlo per scheme, its
  // spread shown). The comparison shown stays until a new one finishes.
  async compare() {
    const schemes = this.comparedSchemes();
    if (schemes.length === 0) {
      $('sim-status').textContent = 'Tick at least one preset to compare beside your scheme.';
      return;
    }
    const input = this.inputOf({ compare: schemes.map((s) => s.scheme) });
    const p = await this.timed(input, 'compare');
    if (p === CANCELLED || (p && !this.confirmed('compare', input, p))) return;
    this.busy(true);
    const shown = !$('sim-compare-out').hidden;
    const previous = shown ? ' (the comparison below is the previous one)' : '';
    $('sim-status').textContent = `Comparing…${previous}`;
    const timing = this.timing;
    if (p) timing.start(p.kind, p.workers, p.steps);
    try {
      const rows = await this.runner.compare(input, (f) => {
        $('sim-progress').value = f;
        $('sim-status').textContent = `Comparing… ${timing.during(f)}${previous}`;
      });
      timing.done();
      this.estimate();
      this.compared = { input, rows };
      const names = ['Your scheme (editor)', ...schemes.map((s) => s.label)];
      if ('ins' in input) renderInsCompareTable($('sim-compare-table'), rows, names);
      else renderCompareTable($('sim-compare-table'), rows, names);
      $('sim-compare-summary').textContent = compareSummary(rows, names);
      showWarnings($('sim-compare-warnings'), 'heading' in (rows[0] ?? {}) ? compareWarnings(rows, names) : rows.flatMap((r, i) => (r.warnings ?? []).map((w) => `${names[i]}: ${w}`)));
      $('sim-compare-out').hidden = false;
      const budget = this.budgetOf();
      const opts = (scale) => ({ labels: ['Your scheme', ...schemes.map((s) => s.label)], budget, scale });
      const canvas = $('sim-compare-chart');
      this.engine.drawSchemes(canvas, rows, opts(fit(canvas)));
      drawn(canvas);
      this.svgs.set('sim-compare-chart', { svg: () => this.engine.schemesSvg(rows, opts(1), 1000, 500), draw: (c, scale) => this.engine.drawSchemes(c, rows, opts(scale)) });
      $('sim-status').textContent = 'Comparison done.';
      $('sim-progress').value = 1;
    } catch (e) {
      if ($('sim-status').textContent !== 'Cancelled.') $('sim-status').textContent = errorText(e);
    } finally {
      this.busy(false);
    }
  }

  cancel() {
    $('sim-status').textContent = 'Cancelled.';
    $('sim-progress').value = 0;
    this.cancels += 1;
    // A probe under way ends too: its kind is probed afresh next time.
    this.probes.cancel();
    for (const stop of this.probeStops) stop();
    this.probeStops.clear();
    this.probing.clear();
    this.probeChain = Promise.resolve();
    this.runner.cancel();
    this.busy(false);
  }
}
