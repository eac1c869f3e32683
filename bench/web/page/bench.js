// The benchmark's main thread: starts the worker, draws the first image (the time from opening
// the page to it is firstImageMs, on performance.now()'s clock, which starts at navigation), then
// asks for a new frame with another --kd each time the last one has been drawn, for a few
// seconds: at most one frame in flight, as the page keeps it.
const query = new URLSearchParams(location.search);
const threaded = query.get('threaded') !== '0';
const seconds = Number(query.get('seconds') || 4);
const base = (query.get('args') || 'files/bunny.obj --size 800x600').split(' ');
const canvas = document.getElementById('view');
const context = canvas.getContext('2d');
const worker = new Worker('worker.js');
const pending = new Map();
let nextId = 1;

worker.onmessage = (event) => {
  const m = event.data;
  const p = pending.get(m.id);
  if (!p) return;
  pending.delete(m.id);
  if (m.type === 'error') p.reject(new Error(m.message));
  else p.resolve(m);
};

function ask(message, transfer = []) {
  const id = nextId++;
  return new Promise((resolve, reject) => {
    pending.set(id, { resolve, reject });
    worker.postMessage({ ...message, id }, transfer);
  });
}

function draw(frame) {
  if (canvas.width !== frame.width) canvas.width = frame.width;
  if (canvas.height !== frame.height) canvas.height = frame.height;
  context.putImageData(
    new ImageData(new Uint8ClampedArray(frame.pixels), frame.width, frame.height), 0, 0);
}

function median(values) {
  const s = [...values].sort((a, b) => a - b);
  const n = s.length;
  return n === 0 ? 0 : n % 2 ? s[(n - 1) / 2] : (s[n / 2 - 1] + s[n / 2]) / 2;
}

async function run() {
  const ready = await ask({ type: 'init', threaded, files: ['files/bunny.obj'] });
  const first = await ask({ type: 'render', args: base });
  draw(first);
  const firstImageMs = performance.now();
  const workerMs = [], roundTripMs = [];
  let frames = 0;
  const start = performance.now();
  while (performance.now() - start < seconds * 1000) {
    const kd = (0.3 + 0.6 * ((frames % 60) / 60)).toFixed(3);
    const sent = performance.now();
    const frame = await ask({ type: 'render', args: [...base, '--kd', kd] });
    draw(frame);
    roundTripMs.push(performance.now() - sent);
    workerMs.push(frame.ms);
    frames++;
  }
  const elapsed = (performance.now() - start) / 1000;
  return {
    firstImageMs, initMs: ready.initMs, threaded: ready.threaded, threads: ready.threads,
    crossOriginIsolated: self.crossOriginIsolated, frames, seconds: elapsed,
    framesPerSecond: frames / elapsed, medianRenderMs: median(workerMs),
    medianRoundTripMs: median(roundTripMs), firstRenderMs: first.ms,
  };
}

run().then(
  (r) => { window.benchResult = r; document.getElementById('result').textContent = JSON.stringify(r, null, 1); },
  (e) => { window.benchResult = { error: String(e) }; });
