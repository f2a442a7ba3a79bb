// The coverage curve: coverage % (0-100) against step, from /world/metrics.
import { fitCanvas } from "./canvas.js";

const PAD = { left: 34, right: 8, top: 8, bottom: 20 };

function axes(ctx, w, h, lastStep) {
  ctx.strokeStyle = "#2b313c";
  ctx.fillStyle = "#8a93a3";
  ctx.font = "10px system-ui, sans-serif";
  ctx.lineWidth = 1;
  ctx.textBaseline = "middle";
  ctx.textAlign = "right";
  for (const p of [0, 25, 50, 75, 100]) {
    const y = PAD.top + (h - PAD.top - PAD.bottom) * (1 - p / 100);
    ctx.beginPath();
    ctx.moveTo(PAD.left, y);
    ctx.lineTo(w - PAD.right, y);
    ctx.stroke();
    ctx.fillText(`${p}%`, PAD.left - 4, y);
  }
  ctx.textAlign = "center";
  ctx.textBaseline = "top";
  ctx.fillText("0", PAD.left, h - PAD.bottom + 4);
  ctx.fillText(`step ${lastStep}`, w - PAD.right - 24, h - PAD.bottom + 4);
}

// `lastStep`: the right end of the x axis (a replay's last step, or now).
export function drawCurve(canvas, curve, lastStep, currentStep) {
  const [ctx, w, h] = fitCanvas(canvas);
  ctx.clearRect(0, 0, w, h);
  const end = Math.max(1, lastStep ?? 0, curve.length ? curve[curve.length - 1][0] : 0);
  axes(ctx, w, h, end);
  const x = (s) => PAD.left + (w - PAD.left - PAD.right) * (s / end);
  const y = (c) => PAD.top + (h - PAD.top - PAD.bottom) * (1 - c / 100);
  if (curve.length) {
    ctx.strokeStyle = "#4fd16b";
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    curve.forEach(([s, c], i) => (i ? ctx.lineTo(x(s), y(c)) : ctx.moveTo(x(s), y(c))));
    ctx.stroke();
  }
  if (currentStep !== null && currentStep !== undefined) {
    ctx.strokeStyle = "#ffcc00";
    ctx.beginPath();
    ctx.moveTo(x(currentStep), PAD.top);
    ctx.lineTo(x(currentStep), h - PAD.bottom);
    ctx.stroke();
  }
}
