// The teaching views, drawn on 2D canvases from data the Rust core computes
// once per boundary (mappingView(), profile()); the sliders only change m.

const RAY_COLOURS = ['#d1495b', '#edae49', '#66a182', '#00798c', '#30638e', '#8e6c8a', '#b56576', '#6b9080'];

function theme() {
  const style = getComputedStyle(document.documentElement);
  const get = (name, fallback) => style.getPropertyValue(name).trim() || fallback;
  return { fg: get('--fg', '#1c2230'), muted: get('--muted', '#5a6375'), panel: get('--panel', '#fff') };
}

/** Sizes the canvas's drawing buffer to its CSS width at this pixel ratio; returns a 2D context in CSS pixels. */
function prepare(canvas, aspect) {
  const ratio = window.devicePixelRatio || 1;
  const width = Math.max(120, canvas.clientWidth || 520);
  const height = Math.round(width * aspect);
  canvas.width = Math.round(width * ratio);
  canvas.height = Math.round(height * ratio);
  canvas.style.height = `${height}px`;
  const ctx = canvas.getContext('2d');
  ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
  ctx.clearRect(0, 0, width, height);
  return { ctx, width, height };
}

function message(ctx, width, height, text, colour) {
  ctx.fillStyle = colour;
  ctx.font = '13px system-ui, sans-serif';
  ctx.textAlign = 'center';
  ctx.fillText(text, width / 2, height / 2, width - 20);
}

/** The warm (m > 0) or cool (m < 0) colour of the deflection, at strength 0..1. */
function deflectionColour(m, strength) {
  const rgb = m > 0 ? [232, 132, 60] : m < 0 ? [54, 122, 196] : [150, 150, 150];
  return `rgba(${rgb.join(',')},${(0.85 * strength).toFixed(3)})`;
}

/**
 * The region in its chart beside the unit disk. `view` is mappingView()'s
 * result, or an Error whose message says why there is no region yet.
 */
export function drawMapping(canvas, view, m) {
  const { ctx, width, height } = prepare(canvas, 0.5);
  const colours = theme();
  if (view instanceof Error) {
    message(ctx, width, height, view.message, colours.muted);
    return;
  }
  const half = width / 2;
  const pad = 22;
  // Chart: fit the boundary into the left square, y up.
  const xs = view.boundary.map((p) => p[0]);
  const ys = view.boundary.map((p) => p[1]);
  const [x0, x1, y0, y1] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
  const scale = Math.min((half - 2 * pad) / (x1 - x0 || 1), (height - 2 * pad) / (y1 - y0 || 1));
  const cx = (half - scale * (x1 - x0)) / 2;
  const cy = (height - scale * (y1 - y0)) / 2;
  const chart = (/** @type {number[]} */ [x, y]) => [cx + (x - x0) * scale, height - (cy + (y - y0) * scale)];
  // Disk: the unit circle in the right square.
  const radius = (Math.min(half, height) - 2 * pad) / 2;
  const disk = (/** @type {number[]} */ [u, v]) => [half + half / 2 + u * radius, height / 2 - v * radius];

  const polyline = (points, map, close = false) => {
    ctx.beginPath();
    points.forEach((p, i) => {
      const [x, y] = map(p);
      if (i === 0) ctx.moveTo(x, y);
      else ctx.lineTo(x, y);
    });
    if (close) ctx.closePath();
  };

  // The plate solution on the disk, w(ρ) sampled by the core from the
  // centre to the rim; the sign of m as hue.
  const shade = ctx.createRadialGradient(half + half / 2, height / 2, 0, half + half / 2, height / 2, radius);
  const profile = view.diskProfile;
  profile.forEach((w, k) => shade.addColorStop(k / (profile.length - 1), deflectionColour(m, w)));
  ctx.beginPath();
  ctx.arc(half + half / 2, height / 2, radius, 0, 2 * Math.PI);
  ctx.fillStyle = shade;
  ctx.fill();
  // Region fill in the chart, as a reminder of where the plate is.
  polyline(view.boundary, chart, true);
  ctx.fillStyle = deflectionColour(m, 0.25);
  ctx.fill();

  ctx.lineWidth = 1;
  ctx.setLineDash([3, 3]);
  ctx.strokeStyle = colours.muted;
  for (const contour of view.contours) {
    polyline(contour, chart);
    ctx.stroke();
  }
  for (const r of view.contourValues) {
    ctx.beginPath();
    ctx.arc(half + half / 2, height / 2, r * radius, 0, 2 * Math.PI);
    ctx.stroke();
  }
  ctx.setLineDash([]);

  // The rays: straight for the paper's radial map, bent by the harmonic one.
  view.rays.forEach((ray, i) => {
    ctx.strokeStyle = RAY_COLOURS[i % RAY_COLOURS.length];
    ctx.lineWidth = 1.5;
    polyline(view.rayCurves[i]?.length > 1 ? view.rayCurves[i] : [view.centre, ray.chart], chart);
    ctx.stroke();
    polyline([[0, 0], ray.disk], disk);
    ctx.stroke();
  });

  // The radial map's creases: its slope jumps across the rays to the corners.
  if (view.creases.length) {
    ctx.save();
    ctx.strokeStyle = colours.fg;
    ctx.globalAlpha = 0.55;
    ctx.lineWidth = 1;
    ctx.setLineDash([1, 3]);
    for (const corner of view.creases) {
      polyline([view.centre, corner], chart);
      ctx.stroke();
    }
    ctx.restore();
  }

  ctx.strokeStyle = colours.fg;
  ctx.lineWidth = 2;
  polyline(view.boundary, chart, true);
  ctx.stroke();
  ctx.beginPath();
  ctx.arc(half + half / 2, height / 2, radius, 0, 2 * Math.PI);
  ctx.stroke();

  const dot = (/** @type {number[]} */ [x, y], /** @type {string} */ label, offset = 6) => {
    ctx.fillStyle = colours.fg;
    ctx.beginPath();
    ctx.arc(x, y, 3.5, 0, 2 * Math.PI);
    ctx.fill();
    ctx.font = 'bold 12px system-ui, sans-serif';
    ctx.textAlign = 'left';
    ctx.fillText(label, x + offset, y - offset);
  };
  dot(chart(view.centre), 'O');
  dot(disk([0, 0]), 'O′');
  for (const mark of view.marks) {
    dot(chart(mark.chart), mark.label);
    dot(disk(mark.disk), `${mark.label}′`);
  }
  ctx.fillStyle = colours.muted;
  ctx.font = '12px system-ui, sans-serif';
  ctx.textAlign = 'center';
  ctx.fillText(view.creases.length ? 'chart (s, t): dotted, the creases' : `chart (s, t), ${view.map} map`, half / 2, height - 6);
  ctx.fillText('unit disk', half + half / 2, height - 6);
}

/**
 * The deflection profile: weight × m against arc length, on a vertical
 * scale `range` that the page keeps steady while a slider moves.
 */
export function drawProfile(canvas, profile, m, range) {
  const { ctx, width, height } = prepare(canvas, 0.38);
  const colours = theme();
  if (profile instanceof Error) {
    message(ctx, width, height, profile.message, colours.muted);
    return;
  }
  const pad = { left: 44, right: 12, top: 14, bottom: 22 };
  const d = profile.distance;
  const length = d[d.length - 1] || 1;
  const x = (s) => pad.left + (s / length) * (width - pad.left - pad.right);
  const y = (v) => pad.top + (0.5 - v / (2 * range)) * (height - pad.top - pad.bottom);

  ctx.strokeStyle = colours.muted;
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.moveTo(pad.left, y(0));
  ctx.lineTo(width - pad.right, y(0));
  ctx.moveTo(pad.left, pad.top);
  ctx.lineTo(pad.left, height - pad.bottom);
  ctx.stroke();
  ctx.setLineDash([3, 3]);
  ctx.beginPath();
  ctx.moveTo(x(profile.centre), pad.top);
  ctx.lineTo(x(profile.centre), height - pad.bottom);
  ctx.stroke();
  ctx.setLineDash([]);

  ctx.fillStyle = colours.muted;
  ctx.font = '11px system-ui, sans-serif';
  ctx.textAlign = 'right';
  ctx.fillText(String(Number(range.toPrecision(2))), pad.left - 4, y(range) + 4);
  ctx.fillText(String(-Number(range.toPrecision(2))), pad.left - 4, y(-range) + 4);
  ctx.fillText('0', pad.left - 4, y(0) + 4);
  ctx.textAlign = 'center';
  ctx.fillText('O', x(profile.centre), height - 6);

  const curve = (weights) => {
    ctx.beginPath();
    weights.forEach((w, i) => {
      const [px, py] = [x(d[i]), y(w * m)];
      if (i === 0) ctx.moveTo(px, py);
      else ctx.lineTo(px, py);
    });
    ctx.stroke();
  };
  ctx.strokeStyle = m >= 0 ? '#c4541a' : '#2f6fb3';
  ctx.lineWidth = 2;
  curve(profile.weight);
  // The exact plate beside the paper's, once solved.
  if (profile.exact) {
    ctx.strokeStyle = colours.fg;
    ctx.lineWidth = 1.5;
    ctx.setLineDash([6, 3]);
    curve(profile.exact);
    ctx.setLineDash([]);
    ctx.textAlign = 'right';
    ctx.fillStyle = colours.muted;
    ctx.fillText('solid: the paper, dashed: the exact plate', width - pad.right, pad.top + 10);
  }
}

/** The formula panel's two lines, with the current numbers substituted. */
export function formulas(plate, readouts) {
  const n = (v) => String(Number(v.toPrecision(6)));
  return {
    D: `D = E h³ / (12 (1 − μ²)) = ${n(plate.E)} × ${n(plate.h)}³ / (12 × (1 − ${n(plate.nu)}²)) = ${n(readouts.D)}`,
    m: `m = q / (64 D) = ${n(plate.q)} / (64 × ${n(readouts.D)}) = ${n(readouts.m)}`,
  };
}
