// Downloads, and the SVG and PNG buttons under every chart. The files'
// contents come from the library (its CSV writers, its plotters SVG
// backend) or from the canvas (PNG). Values are SI.

export function download(name, type, data) {
  const blob = data instanceof Blob ? data : new Blob([data], { type });
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

// The results as JSON: the scenario (SI) and the library's prediction.
export function resultsJson(scenario, prediction) {
  return JSON.stringify({ scenario, prediction }, null, 2);
}

// The PNG's width: 2× the chart's size on screen, or the width chosen in
// the page's "PNG width" menu (`#png-width`, px).
function pngWidth(canvas) {
  const chosen = Number(/** @type {HTMLSelectElement | null} */ (document.getElementById('png-width'))?.value);
  const css = canvas.getBoundingClientRect().width || canvas.width;
  return chosen > 0 ? chosen : 2 * css;
}

// The chart `canvas` as a PNG: drawn again by the library onto a canvas of
// the export's width (`draw(canvas, scale)`, fonts and lines scaled with
// it), or, without a drawer, the canvas as it is.
export function chartPng(canvas, draw) {
  let source = canvas;
  if (draw) {
    const r = canvas.getBoundingClientRect();
    const scale = Math.min(Math.max(pngWidth(canvas) / (r.width || 1), 0.25), 8);
    source = document.createElement('canvas');
    source.width = Math.round((r.width || canvas.width) * scale);
    source.height = Math.round((r.height || canvas.height) * scale);
    draw(source, scale);
  }
  return new Promise((resolve, reject) => {
    source.toBlob((b) => (b ? resolve(b) : reject(new Error('PNG export failed'))), 'image/png');
  });
}

// SVG and PNG buttons under every chart (ids `<canvas id>-svg`, `-png`),
// named for what they give ("Position error over time … as SVG").
// `exportOf(id)` gives a drawn chart's `{svg(), draw(canvas, scale)}` (null
// if it has none); a chart not drawn yet exports nothing.
export function chartExports(exportOf) {
  for (const canvas of /** @type {NodeListOf<HTMLCanvasElement>} */ (document.querySelectorAll('figure > canvas'))) {
    const { id } = canvas;
    const cap = document.createElement('figcaption');
    cap.className = 'export-chart';
    const name = canvas.getAttribute('aria-label') || 'Chart';
    for (const [kind, label] of [['svg', 'SVG'], ['png', 'PNG']]) {
      const b = document.createElement('button');
      b.type = 'button';
      b.id = `${id}-${kind}`;
      b.textContent = label;
      b.setAttribute('aria-label', `${name}, as ${label}`);
      b.title = `${name}, as ${label}`;
      b.addEventListener('click', async () => {
        if (!canvas.dataset.drawn) return;
        const chart = exportOf(id);
        if (kind === 'png') {
          download(`${id}.png`, 'image/png', await chartPng(canvas, chart?.draw));
          return;
        }
        const text = chart?.svg();
        if (text) download(`${id}.svg`, 'image/svg+xml', text);
      });
      cap.append(b, ' ');
    }
    canvas.after(cap);
  }
}
