// The WebAssembly modules of the site (build/web/, made by ./scripts/build_web.sh) against the
// native renderer: for every scene below, the module's pixels are the bytes `shadelab render`
// writes to a PNG for the same arguments, in the single-threaded and in the threaded module.
// The scenes cover every shading, interpolation and normals mode, supersampling, sRGB, alpha,
// two-sided lighting, culling, the terms, each light type with attenuation and spot cones, the
// demo scene, every gallery scene file, the bunny, the primitives, each mesh format and an OBJ
// with its .mtl; and a few pixels explained give the JSON `shadelab explain --json` prints.
// Native and module read the same files by the same relative paths: the native command runs in
// a folder laid out as the module's /files.
//
//   node tests/web/node_identity.test.mjs
// Environment: SHADELAB_CLI (native shadelab), SHADELAB_SOURCE_DIR (the checkout),
// SHADELAB_WEB_DIR (the site; default SOURCE_DIR/build/web).
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import { createRequire } from 'node:module';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import zlib from 'node:zlib';

const here = path.dirname(fileURLToPath(import.meta.url));
const sourceDir = process.env.SHADELAB_SOURCE_DIR || path.resolve(here, '../..');
const webDir = process.env.SHADELAB_WEB_DIR || path.join(sourceDir, 'build/web');
const cli = process.env.SHADELAB_CLI || path.join(sourceDir, 'build/release/shadelab');

function fail(message) {
  console.error(`node_identity: FAIL: ${message}`);
  process.exit(1);
}

for (const name of ['shadelab.js', 'shadelab.wasm', 'shadelab-threads.js', 'shadelab-threads.wasm',
  'files/index.json']) {
  if (!fs.existsSync(path.join(webDir, name)))
    fail(`${path.join(webDir, name)} is missing: build the site with ./scripts/build_web.sh`);
}
if (!fs.existsSync(cli)) fail(`${cli} is missing: build the native release (cmake --build --preset release)`);

// --- PNG decoding (8-bit RGB or RGBA, as the native writer makes it) -----------------------

function decodePng(bytes) {
  let offset = 8;
  let width = 0, height = 0, channels = 0;
  const idat = [];
  while (offset < bytes.length) {
    const length = bytes.readUInt32BE(offset);
    const type = bytes.toString('latin1', offset + 4, offset + 8);
    const data = bytes.subarray(offset + 8, offset + 8 + length);
    if (type === 'IHDR') {
      width = data.readUInt32BE(0);
      height = data.readUInt32BE(4);
      if (data[8] !== 8 || data[12] !== 0) throw new Error('PNG: not 8-bit, or interlaced');
      channels = { 2: 3, 6: 4 }[data[9]];
      if (!channels) throw new Error(`PNG: colour type ${data[9]}`);
    } else if (type === 'IDAT') {
      idat.push(data);
    }
    offset += 12 + length;
  }
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const pixels = Buffer.alloc(stride * height);
  for (let y = 0; y < height; ++y) {
    const filter = raw[y * (stride + 1)];
    const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    const out = pixels.subarray(y * stride, (y + 1) * stride);
    const prev = y > 0 ? pixels.subarray((y - 1) * stride, y * stride) : Buffer.alloc(stride);
    for (let i = 0; i < stride; ++i) {
      const a = i >= channels ? out[i - channels] : 0;
      const b = prev[i];
      const c = i >= channels ? prev[i - channels] : 0;
      let p;
      switch (filter) {
        case 0: p = 0; break;
        case 1: p = a; break;
        case 2: p = b; break;
        case 3: p = (a + b) >> 1; break;
        case 4: {
          const e = a + b - c, pa = Math.abs(e - a), pb = Math.abs(e - b), pc = Math.abs(e - c);
          p = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
          break;
        }
        default: throw new Error(`PNG: filter ${filter}`);
      }
      out[i] = (line[i] + p) & 0xff;
    }
  }
  const rgba = Buffer.alloc(width * height * 4);
  for (let i = 0; i < width * height; ++i) {
    for (let k = 0; k < 3; ++k) rgba[4 * i + k] = pixels[channels * i + k];
    rgba[4 * i + 3] = channels === 4 ? pixels[4 * i + 3] : 255;
  }
  return { width, height, rgba };
}

// --- the files: the site's files/ plus a few written here, laid out alike for both ----------

const work = fs.mkdtempSync(path.join(os.tmpdir(), 'shadelab_node_identity_'));
process.on('exit', () => fs.rmSync(work, { recursive: true, force: true }));
const nativeFiles = path.join(work, 'files');
fs.cpSync(path.join(webDir, 'files'), nativeFiles, { recursive: true });
const extra = {
  'test/lit.obj': [
    'mtllib lit.mtl',
    'v -1 -1 0', 'v 1 -1 0', 'v 1 1 0', 'v -1 1 0', 'v 0 0 1',
    'usemtl red', 'f 1 2 5', 'f 2 3 5',
    'usemtl blue', 'f 3 4 5', 'f 4 1 5', '',
  ].join('\n'),
  'test/lit.mtl': [
    'newmtl red', 'Ka 0.2 0 0', 'Kd 0.9 0.1 0.1', 'Ks 0.5 0.5 0.5', 'Ns 20',
    'newmtl blue', 'Kd 0.1 0.2 0.9', 'Ke 0 0 0.1', '',
  ].join('\n'),
};
for (const [name, text] of Object.entries(extra)) {
  fs.mkdirSync(path.dirname(path.join(nativeFiles, name)), { recursive: true });
  fs.writeFileSync(path.join(nativeFiles, name), text);
}
for (const name of ['cube_binary_le.ply', 'cube_ascii.stl', 'tetrahedron.off', 'cube_mixed_forms.obj'])
  fs.copyFileSync(path.join(sourceDir, 'tests/data/good', name), path.join(nativeFiles, 'test', name));

function listFiles(dir, prefix = '') {
  const out = [];
  for (const entry of fs.readdirSync(dir, { withFileTypes: true })) {
    const rel = prefix ? `${prefix}/${entry.name}` : entry.name;
    if (entry.isDirectory()) out.push(...listFiles(path.join(dir, entry.name), rel));
    else out.push(rel);
  }
  return out;
}
const allFiles = listFiles(nativeFiles);

// --- the scenes ----------------------------------------------------------------------------

const small = ['--size', '64x48'];
const cases = [
  [],  // the demo scene
  ['bunny.obj', '--size', '320x240'],
  ['bunny.obj', '--size', '200x150', '--ssaa', '2', '--srgb', '--ks', '0.3', '--shininess', '24'],
];
for (const shading of ['flat', 'gouraud', 'phong'])
  for (const interpolation of ['perspective', 'screen'])
    cases.push(['sphere:10:20', ...small, '--shading', shading, '--interpolation', interpolation,
      '--ks', '0.6']);
for (const normals of ['auto', 'mean', 'area', 'angle'])
  cases.push(['torus:12:24', ...small, '--normals', normals, '--crease', '40', '--shading', 'gouraud']);
for (const ssaa of ['2', '3', '4'])
  cases.push(['cube', ...small, '--ssaa', ssaa, '--azimuth', '30']);
cases.push(
  ['sphere:16:32', ...small, '--srgb', '--specular', 'blinn', '--ks', '0.8', '--shininess', '60'],
  ['sphere:16:32', ...small, '--srgb', 'off', '--color', '0.9,0.5,0.1', '--specular-color', '0.2,0.4,1',
    '--emission', '0.05,0,0.1', '--ka', '0.3', '--ambient', '0.4,0.3,0.2'],
  ['plane:6', ...small, '--two-sided', 'on', '--eye', '0.3,0.2,-3', '--target', '0,0,0'],
  ['plane:6', ...small, '--two-sided', 'off', '--cull', 'none', '--eye', '0.3,0.2,-3', '--target', '0,0,0'],
  ['cube', ...small, '--cull', 'front'],
  ['cube', ...small, '--cull', 'back', '--rasterizer', 'reference'],
  ['sphere:12:24', ...small, '--terms', 'ambient'],
  ['sphere:12:24', ...small, '--terms', 'diffuse,specular', '--ks', '0.7'],
  ['sphere:12:24', ...small, '--terms', 'specular', '--ks', '0.9', '--shading', 'gouraud'],
  ['sphere:16:32', ...small, '--light', 'position=2,2,2 attenuation=1,0.3,0.1 diffuse=1,0.8,0.6'],
  ['sphere:16:32', ...small, '--light', 'type=spot position=0,3,1 direction=0,-1,-0.3 cutoff=20 exponent=10',
    '--light', 'type=spot position=-2,0,2 direction=1,0,-1 cutoff=35 attenuation=1,0,0.05'],
  ['sphere:16:32', ...small, '--light', 'type=directional direction=-1,-1,-1 specular=0.2,0.2,1',
    '--light', 'space=camera position=1,1,0'],
  ['sphere:12:24', ...small, '--background', '0.2,0.4,0.6,0', '--ssaa', '2'],
  ['sphere:12:24', ...small, '--background', '1,1,1,0.5', '--srgb'],
  ['sphere:12:24', ...small, '--projection', 'orthographic', '--up-axis', 'z', '--zoom', '1.5'],
  ['sphere:12:24', ...small, '--eye', '1,2,3', '--target', '0,0.2,0', '--up', '0,1,0', '--fov', '30',
    '--near', '1', '--far', '10'],
  ['test/lit.obj', ...small, '--file-colors', 'on'],
  ['test/lit.obj', ...small, '--file-colors', 'off', '--shading', 'flat'],
  ['test/cube_binary_le.ply', ...small, '--shading', 'flat'],
  ['test/cube_ascii.stl', ...small, '--up-axis', 'z'],
  ['test/tetrahedron.off', ...small],
  ['test/cube_mixed_forms.obj', ...small, '--shading', 'gouraud'],
);
for (const file of allFiles.filter((f) => /^gallery\/[^/]*\.toml$/.test(f) && !f.endsWith('.sheet.toml')).sort())
  cases.push(['--scene', file]);
cases.push(['--scene', 'gallery/03_specular.toml', '--ks', '0.25', '--shininess', '200'],
  ['--scene', 'gallery/07_shading_methods.toml', '--shading', 'flat', '--threads', '1']);

// Pixels explained (`shadelab explain ARGS --pixel X,Y --json`): the same JSON from the module.
const explained = [
  [['sphere:10:20', ...small, '--shading', 'flat'], 30, 20],
  [['sphere:10:20', ...small, '--shading', 'gouraud', '--ssaa', '2', '--srgb'], 33, 25],
  [['sphere:16:32', ...small, '--light', 'type=spot position=0,3,1 direction=0,-1,-0.3 cutoff=30',
    '--light', 'type=directional direction=-1,-1,-1', '--ks', '0.7'], 28, 22],
  [['--scene', 'gallery/04_attenuation.toml'], 40, 40],
];

// --- native images -------------------------------------------------------------------------

function runNative(args, out) {
  return new Promise((resolve, reject) => {
    const child = spawn(cli, ['render', ...args, '-o', out], { cwd: nativeFiles, stdio: ['ignore', 'ignore', 'pipe'] });
    let err = '';
    child.stderr.on('data', (d) => { err += d; });
    child.on('error', reject);
    child.on('close', (code) => {
      if (code === 0) resolve();
      else reject(new Error(`shadelab render ${args.join(' ')}: exit ${code}: ${err}`));
    });
  });
}

function nativeExplanation(args, x, y) {
  return new Promise((resolve, reject) => {
    const child = spawn(cli, ['explain', ...args, '--pixel', `${x},${y}`, '--json'],
      { cwd: nativeFiles, stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '', err = '';
    child.stdout.on('data', (d) => { out += d; });
    child.stderr.on('data', (d) => { err += d; });
    child.on('error', reject);
    child.on('close', (code) => {
      if (code === 0) resolve(out.trim());
      else reject(new Error(`shadelab explain ${args.join(' ')}: exit ${code}: ${err}`));
    });
  });
}

async function nativeImages() {
  const outDir = path.join(work, 'native');
  fs.mkdirSync(outDir);
  const images = new Array(cases.length);
  let next = 0;
  const worker = async () => {
    while (next < cases.length) {
      const i = next++;
      const out = path.join(outDir, `${i}.png`);
      await runNative(cases[i], out);
      images[i] = decodePng(fs.readFileSync(out));
    }
  };
  await Promise.all([worker(), worker()]);
  return images;
}

// --- the modules ---------------------------------------------------------------------------

const require = createRequire(import.meta.url);

async function loadModule(name) {
  const create = require(path.join(webDir, `${name}.js`));
  // The loader would fetch() the .wasm by its path, which node's fetch cannot; it is given here.
  const Module = await create({
    wasmBinary: fs.readFileSync(path.join(webDir, `${name}.wasm`)),
    locateFile: (file) => path.join(webDir, file),
    print: () => {},
    printErr: (text) => console.error(`[${name}] ${text}`),
  });
  for (const file of allFiles) {
    const target = `/files/${file}`;
    Module.FS.mkdirTree(path.posix.dirname(target));
    Module.FS.writeFile(target, fs.readFileSync(path.join(nativeFiles, file)));
  }
  return Module;
}

function compare(name, Module, expected) {
  const session = new Module.Session();
  let mismatches = 0;
  const start = performance.now();
  cases.forEach((args, i) => {
    let frame;
    try {
      frame = session.render(args);
    } catch (e) {
      console.error(`${name}: FAIL [${args.join(' ')}]: ${e.message}`);
      ++mismatches;
      return;
    }
    const want = expected[i];
    const got = Buffer.from(frame.pixels.buffer, frame.pixels.byteOffset, frame.pixels.length);
    if (frame.width !== want.width || frame.height !== want.height || !got.equals(want.rgba)) {
      let differing = 0;
      for (let k = 0; k < Math.min(got.length, want.rgba.length); ++k) differing += got[k] !== want.rgba[k];
      console.error(`${name}: FAIL [${args.join(' ')}]: ${frame.width}x${frame.height} vs native ` +
        `${want.width}x${want.height}, ${differing} bytes differ`);
      ++mismatches;
    }
  });
  explained.forEach(([args, x, y], i) => {
    let got;
    try {
      got = session.explain(args, x, y);
    } catch (e) {
      console.error(`${name}: FAIL: explain [${args.join(' ')}] ${x},${y}: ${e.message}`);
      ++mismatches;
      return;
    }
    if (JSON.stringify(JSON.parse(got)) !== JSON.stringify(JSON.parse(expectedExplanations[i]))) {
      console.error(`${name}: FAIL: explain [${args.join(' ')}] ${x},${y}:\n${got}\nnative:\n${expectedExplanations[i]}`);
      ++mismatches;
    }
  });
  // An error is the CLI's message, as a JavaScript Error.
  try {
    session.render(['sphere', '--shading', 'phongg']);
    console.error(`${name}: FAIL: a bad option gave no error`);
    ++mismatches;
  } catch (e) {
    if (!(e instanceof Error) || !e.message.includes('--shading')) {
      console.error(`${name}: FAIL: a bad option's error is ${e}`);
      ++mismatches;
    }
  }
  session.delete();
  const ms = performance.now() - start;
  console.log(`${name}: ${cases.length} scenes and ${explained.length} explanations, ${mismatches} differing from native, ${ms.toFixed(0)} ms ` +
    `(threads: ${Module.threads()})`);
  return mismatches;
}

const started = performance.now();
const expected = await nativeImages();
const expectedExplanations = await Promise.all(explained.map(([args, x, y]) => nativeExplanation(args, x, y)));
console.log(`native: ${cases.length} scenes in ${(performance.now() - started).toFixed(0)} ms`);
let failures = 0;
failures += compare('shadelab', await loadModule('shadelab'), expected);
failures += compare('shadelab-threads', await loadModule('shadelab-threads'), expected);
console.log(`node_identity: ${failures === 0 ? 'PASS' : 'FAIL'}: ${cases.length} scenes x 2 modules, ` +
  `${failures} failing, ${(performance.now() - started).toFixed(0)} ms`);
// The threaded module's workers would keep node alive.
process.exit(failures === 0 ? 0 : 1);
