// A result outside the INS model's validity, marked where it is shown.

import { formatNumber } from './units.js';

// Marks a cell as outside the small-angle model `o` (the library's
// `Outside`): a dagger, and why on hover.
export function markOutside(cell, o) {
  cell.classList.add('outside');
  cell.dataset.outside = String(o.attitude);
  cell.title = `Outside the small-angle model: the attitude error reaches ${formatNumber(o.attitude, 3)} rad, over ${o.limit} rad; the linear model's number, not the navigator's`;
  if (!cell.textContent.endsWith('†')) cell.append(' †');
}
