// Live line charts (uPlot): a rolling window, redrawn at most a few times a second.
import uPlot from 'uplot';

const WINDOW_S = 60;
const REDRAW_MS = 250;
const COLORS = ['#e8a33d', '#5b8def', '#8fd694', '#e5484d', '#c38bf0', '#4fd1c5', '#f0b429', '#9aa4b1'];

export class Chart {
  // `series`: [{label, color?, dash?}]
  constructor(parent, title, series, unit) {
    this.el = document.createElement('div');
    this.el.className = 'chart';
    const h = document.createElement('h3');
    h.textContent = unit ? `${title} (${unit})` : title;
    this.el.appendChild(h);
    parent.appendChild(this.el);
    this.data = [[], ...series.map(() => [])];
    this.dirty = false;
    this.last = 0;
    const width = Math.max(parent.clientWidth / Math.max(Math.floor(parent.clientWidth / 430), 1) - 14, 300);
    this.plot = new uPlot({
      width, height: 150,
      legend: { live: false },
      cursor: { drag: { x: false, y: false } },
      scales: { x: { time: true } },
      axes: [
        { stroke: '#8b97a6', grid: { stroke: '#2f3a48' }, ticks: { stroke: '#2f3a48' } },
        { stroke: '#8b97a6', grid: { stroke: '#2f3a48' }, ticks: { stroke: '#2f3a48' }, size: 50 },
      ],
      series: [{}, ...series.map((s, i) => ({
        label: s.label, stroke: s.color || COLORS[i % COLORS.length], width: 1.5, dash: s.dash,
        points: { show: false }, spanGaps: true,
      }))],
    }, this.data, this.el);
  }

  // Adds one sample at `t_s` (Unix seconds); `values` aligned with the series (null: gap).
  push(t_s, values) {
    const n = this.data[0].length;
    if (n && t_s <= this.data[0][n - 1]) return;
    this.data[0].push(t_s);
    values.forEach((v, i) => this.data[i + 1].push(v == null || !isFinite(v) ? null : v));
    const cut = t_s - WINDOW_S;
    let k = 0;
    while (k < this.data[0].length && this.data[0][k] < cut) k++;
    if (k) this.data.forEach(a => a.splice(0, k));
    this.dirty = true;
    const now = performance.now();
    if (now - this.last > REDRAW_MS) this.redraw();
  }

  // Puts older samples (the recorder's history) in front of what the chart holds:
  // `points` is [[t_s, values], ...] in time order; samples not older than the first held one
  // are skipped.
  prepend(points) {
    const first = this.data[0].length ? this.data[0][0] : Infinity;
    const older = points.filter(([t]) => t < first);
    if (!older.length) return;
    this.data[0].unshift(...older.map(([t]) => t));
    for (let i = 1; i < this.data.length; i++) {
      this.data[i].unshift(...older.map(([, v]) => (v[i - 1] == null || !isFinite(v[i - 1]) ? null : v[i - 1])));
    }
    const cut = this.data[0][this.data[0].length - 1] - WINDOW_S;
    let k = 0;
    while (k < this.data[0].length && this.data[0][k] < cut) k++;
    if (k) this.data.forEach(a => a.splice(0, k));
    this.dirty = true;
  }

  redraw() {
    if (!this.dirty) return;
    this.dirty = false;
    this.last = performance.now();
    this.plot.setData(this.data);
  }

  get samples() { return this.data[0].length; }

  destroy() {
    this.plot.destroy();
    this.el.remove();
  }
}
