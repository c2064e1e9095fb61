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

export function chartPng(chartId) {
  return new Promise((resolve, reject) => {
    document.getElementById(chartId).toBlob((b) => (b ? resolve(b) : reject(new Error('PNG export failed'))), 'image/png');
  });
}

// SVG and PNG buttons under every chart (ids `<canvas id>-svg`, `-png`).
// `svgOf(id)` gives a drawn chart's SVG text (null if it has none); a chart
// not drawn yet exports nothing.
export function chartExports(svgOf) {
  for (const canvas of document.querySelectorAll('figure > canvas')) {
    const { id } = canvas;
    const cap = document.createElement('figcaption');
    cap.className = 'export-chart';
    for (const [kind, label] of [['svg', 'SVG'], ['png', 'PNG']]) {
      const b = document.createElement('button');
      b.type = 'button';
      b.id = `${id}-${kind}`;
      b.textContent = label;
      b.addEventListener('click', async () => {
        if (!canvas.dataset.drawn) return;
        if (kind === 'png') {
          download(`${id}.png`, 'image/png', await chartPng(id));
          return;
        }
        const text = svgOf(id);
        if (text) download(`${id}.svg`, 'image/svg+xml', text);
      });
      cap.append(b, ' ');
    }
    canvas.after(cap);
  }
}
