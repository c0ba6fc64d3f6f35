// Draws the README picture (tooling only): a .lop boundary loop as a quadrangulate request,
// and the service's answer, side by side in one oblique-projected SVG.
// Usage: node readme-picture.mjs LOOP.lop request.json        (writes the request)
//        node readme-picture.mjs LOOP.lop request.json response.json out.svg
import { readFileSync, writeFileSync } from "node:fs";

const [lopPath, requestPath, responsePath, svgPath] = process.argv.slice(2);

function deBoor(p, knots, cps, t) {
  const n = cps.length - 1;
  let span = p;
  while (span < n && t >= knots[span + 1]) span++;
  const d = [];
  for (let j = 0; j <= p; j++) d.push([...cps[j + span - p]]);
  for (let r = 1; r <= p; r++)
    for (let j = p; j >= r; j--) {
      const lo = knots[j + span - p], hi = knots[j + 1 + span - r];
      const a = hi > lo ? (t - lo) / (hi - lo) : 0;
      d[j] = d[j].map((x, k) => (1 - a) * d[j - 1][k] + a * x);
    }
  return d[p];
}

function readLop(path, samples = 60) {
  const nums = readFileSync(path, "utf8").trim().split(/\s+/).map(Number);
  let i = 0;
  const curves = [];
  const n = nums[i++];
  for (let c = 0; c < n; c++) {
    const p = nums[i++], nk = nums[i++];
    const knots = nums.slice(i, i + nk); i += nk;
    const np = nums[i++];
    const cps = [];
    for (let k = 0; k < np; k++) { cps.push(nums.slice(i, i + 3)); i += 3; }
    const t0 = knots[p], t1 = knots[np];
    const pts = [];
    for (let k = 0; k < samples; k++) pts.push(deBoor(p, knots, cps, t0 + ((t1 - t0) * k) / (samples - 1)));
    pts[0] = cps[0]; pts[samples - 1] = cps[np - 1];
    curves.push({ id: `side${c}`, points: pts.map((q) => q.map((x) => +x.toFixed(6))) });
  }
  return { curves, cycles: [curves.map((c) => c.id)] };
}

const request = readLop(lopPath);
if (!responsePath) {
  writeFileSync(requestPath, JSON.stringify(request));
  process.exit(0);
}
const response = JSON.parse(readFileSync(responsePath, "utf8"));
const project = ([x, y, z]) => [x - 0.5 * y, -(z + 0.35 * y)];  // oblique view
const all = request.curves.flatMap((c) => c.points).map(project);
const xs = all.map((p) => p[0]), ys = all.map((p) => p[1]);
const [x0, x1, y0, y1] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
const W = 360, s = (W - 40) / Math.max(x1 - x0, y1 - y0), H = Math.ceil((y1 - y0) * s + 60);
const at = (p, dx) => { const q = project(p); return `${((q[0] - x0) * s + 20 + dx).toFixed(1)},${((q[1] - y0) * s + 40).toFixed(1)}`; };
const colors = ["#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf"];
let svg = `<svg xmlns="http://www.w3.org/2000/svg" width="${2 * W}" height="${H}" font-family="sans-serif" font-size="14">\n`;
svg += `<rect width="100%" height="100%" fill="white"/>\n`;
svg += `<text x="20" y="22">input: ${request.curves.length} design curves, one cycle</text>\n`;
svg += `<text x="${W + 20}" y="22">output: ${response.stats.quads} quads, ${response.stats.patches} patches</text>\n`;
request.curves.forEach((c, k) => {
  svg += `<polyline fill="none" stroke="${colors[k % colors.length]}" stroke-width="2.5" points="${c.points.map((p) => at(p, 0)).join(" ")}"/>\n`;
});
const v = response.mesh.vertices;
svg += `<g fill="#eef3fb" stroke="#4a5a7a" stroke-width="0.6">\n`;
for (const f of response.mesh.faces) svg += `<polygon points="${f.map((i) => at(v[i], W)).join(" ")}"/>\n`;
svg += `</g>\n`;
request.curves.forEach((c, k) => {
  svg += `<polyline fill="none" stroke="${colors[k % colors.length]}" stroke-width="2" points="${c.points.map((p) => at(p, W)).join(" ")}"/>\n`;
});
svg += `</svg>\n`;
writeFileSync(svgPath, svg);
