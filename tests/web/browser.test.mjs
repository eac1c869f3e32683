// The page in a real browser (CTest web.browser): Debian's Chromium, headless, driven by
// puppeteer-core (apps/web/package.json), against the built site (build/web) served by
// scripts/serve_web.py on a free port of 127.0.0.1. What a student relies on: the page loads
// (the threaded build when the server sends the isolation headers, the single-threaded one when
// it does not), the canvas holds exactly the pixels `shadelab render` writes for the page's state,
// a slider changes the image and the link, a dropped mesh renders, a shared link restores its
// state, and a click explains a pixel with its arrows drawn. A screenshot of the page is kept in
// build/web-test/page.png (scripts/readme_images.sh copies it into the README's pictures).
//
//   node tests/web/browser.test.mjs     (SHADELAB_CLI names the native CLI to compare with)
import assert from 'node:assert/strict';
import {spawn, spawnSync} from 'node:child_process';
import {existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync} from 'node:fs';
import {createRequire} from 'node:module';
import {tmpdir} from 'node:os';
import {dirname, join, resolve} from 'node:path';
import {after, before, test} from 'node:test';
import {fileURLToPath} from 'node:url';

const sourceDir = process.env.SHADELAB_SOURCE_DIR ||
                  resolve(dirname(fileURLToPath(import.meta.url)), '..', '..');
const webDir = process.env.SHADELAB_WEB_DIR || join(sourceDir, 'build', 'web');
const cli = process.env.SHADELAB_CLI || join(sourceDir, 'build', 'release', 'shadelab');
const chromium = process.env.SHADELAB_CHROMIUM || '/usr/lib/chromium/chromium';
const artifacts = process.env.SHADELAB_WEB_TEST_OUT || join(sourceDir, 'build', 'web-test');
const python = existsSync('/usr/bin/python3') ? '/usr/bin/python3' : 'python3';

// What the test needs, each missing one named with the command that provides it: a failure,
// never a skip, so that a CI without the web build says so.
function requirements() {
    const missing = [];
    if (!existsSync(join(webDir, 'index.html')))
        missing.push(`${webDir}/index.html is missing: build the site with ./scripts/build_web.sh`);
    if (!existsSync(join(sourceDir, 'apps', 'web', 'node_modules', 'puppeteer-core')))
        missing.push('puppeteer-core is not installed: run `npm ci` in apps/web (scripts/setup.sh does)');
    if (!existsSync(chromium))
        missing.push(`${chromium} is missing: install Debian's chromium (scripts/setup.sh does)`);
    if (!existsSync(cli)) missing.push(`${cli} is missing: build the release preset`);
    return missing;
}

const work = mkdtempSync(join(tmpdir(), 'shadelab-browser-'));
const servers = [];
let browser = null;
let isolatedUrl = null;
let plainUrl = null;

// serve_web.py on port 0; its first line of output is the URL it listens on.
function startServer(...flags) {
    return new Promise((resolvePromise, reject) => {
        const child = spawn(python, [join(sourceDir, 'scripts', 'serve_web.py'), '--port', '0',
                                     ...flags, webDir], {stdio: ['ignore', 'pipe', 'pipe']});
        servers.push(child);
        let out = '', err = '';
        child.stdout.setEncoding('utf8');
        child.stdout.on('data', (chunk) => {
            out += chunk;
            const newline = out.indexOf('\n');
            if (newline >= 0) resolvePromise(out.slice(0, newline).trim());
        });
        child.stderr.on('data', (chunk) => { err += chunk; });
        child.on('exit', (code) => reject(new Error(`serve_web.py exited with ${code}: ${err}`)));
    });
}

function stopProcess(child) {
    return new Promise((resolvePromise) => {
        if (child.exitCode !== null || child.signalCode !== null) return resolvePromise();
        child.once('exit', () => resolvePromise());
        try {
            process.kill(child.pid, 'SIGTERM');
        } catch {
            // It ended on its own since exitCode was read; 'exit' follows.
        }
    });
}

// The fragment's pairs as `shadelab render` arguments (spec.md "The state"): `mesh` is the MESH
// argument, `scene` is --scene, a bare name is a flag alone. files maps the page's file names
// (the site's files/, a dropped file) to the files on disk.
function fragmentArgs(fragment, files = {}) {
    const args = [];
    const text = fragment.startsWith('#') ? fragment.slice(1) : fragment;
    for (const raw of text.split('&')) {
        if (raw === '') continue;
        const equals = raw.indexOf('=');
        const name = decodeURIComponent(equals < 0 ? raw : raw.slice(0, equals));
        const value = equals < 0 ? null : decodeURIComponent(raw.slice(equals + 1));
        const file = (v) => files[v] || (existsSync(join(webDir, 'files', v)) ? join(webDir, 'files', v) : v);
        if (name === 'mesh') args.push(file(value));
        else if (name === 'scene') args.push('--scene', file(value));
        else if (value === null) args.push(`--${name}`);
        else args.push(`--${name}`, value);
    }
    return args;
}

// The value of name in a fragment ("#a=1&b=2"), decoded; undefined when it has none.
function fragmentValue(fragment, name) {
    for (const raw of fragment.replace(/^#/, '').split('&')) {
        const equals = raw.indexOf('=');
        if (equals > 0 && decodeURIComponent(raw.slice(0, equals)) === name)
            return decodeURIComponent(raw.slice(equals + 1));
    }
    return undefined;
}

// The native image for a fragment: RGB bytes of the PPM `shadelab render` writes.
function nativeImage(fragment, files) {
    const output = join(work, 'native.ppm');
    const args = ['render', ...fragmentArgs(fragment, files), '-o', output];
    const result = spawnSync(cli, args, {encoding: 'utf8', cwd: work});
    assert.equal(result.status, 0, `shadelab ${args.join(' ')} failed: ${result.stderr}`);
    const bytes = readFileSync(output);
    const header = bytes.toString('latin1', 0, 64).match(/^P6\s+(\d+)\s+(\d+)\s+255\s/);
    assert.ok(header, 'the native PPM has a P6 header');
    return {width: Number(header[1]), height: Number(header[2]),
            rgb: bytes.subarray(header[0].length), args};
}

// Waits until the page shows the frame of its current state (lastFrame names the state it was
// rendered for), then compares the canvas pixels with the native image of that state.
async function expectCanvasEqualsNative(page, files = {}) {
    await page.waitForFunction(() => {
        const frame = window.shadelab.lastFrame;
        return frame && frame.fragment === window.shadelab.state();
    }, {timeout: 20000, polling: 50});
    const fragment = await page.evaluate(() => window.shadelab.state());
    const native = nativeImage(fragment, files);
    const result = await page.evaluate((expected, width, height) => {
        const canvas = document.getElementById('image');
        if (canvas.width !== width || canvas.height !== height)
            return {size: `${canvas.width}x${canvas.height}`};
        const rgba = canvas.getContext('2d').getImageData(0, 0, width, height).data;
        const rgb = Uint8Array.from(atob(expected), (c) => c.charCodeAt(0));
        let differing = 0, first = -1;
        for (let i = 0, j = 0; j < rgb.length; i += 4, j += 3) {
            if (rgba[i] !== rgb[j] || rgba[i + 1] !== rgb[j + 1] || rgba[i + 2] !== rgb[j + 2] ||
                rgba[i + 3] !== 255) {
                ++differing;
                if (first < 0) first = j / 3;
            }
        }
        return {differing, first, firstCanvas: first < 0 ? null : Array.from(rgba.slice(first * 4, first * 4 + 4)),
                firstNative: first < 0 ? null : Array.from(rgb.slice(first * 3, first * 3 + 3))};
    }, Buffer.from(native.rgb).toString('base64'), native.width, native.height);
    assert.equal(result.size, undefined,
                 `the canvas is ${result.size}, the native image ${native.width}x${native.height} (#${fragment})`);
    assert.equal(result.differing, 0,
                 `${result.differing} pixels differ from \`shadelab ${native.args.join(' ')}\`; the first at ` +
                 `(${result.first % native.width}, ${Math.floor(result.first / native.width)}): ` +
                 `canvas ${result.firstCanvas}, native ${result.firstNative}`);
    return {fragment, native};
}

// The files the page's render worker (worker.js) loaded: the module's .js and .wasm among them.
// The module's own pthread workers are not asked: they wait on atomics and never answer.
async function workerResources(page) {
    const worker = page.workers().find((w) => new URL(w.url()).pathname === '/worker.js');
    assert.ok(worker, `the page's worker.js runs (workers: ${page.workers().map((w) => w.url())})`);
    return worker.evaluate(
        () => performance.getEntriesByType('resource').map((entry) => new URL(entry.name).pathname));
}

async function openPage(url) {
    const page = await browser.newPage();
    const errors = [];
    page.on('pageerror', (error) => errors.push(String(error)));
    await page.setViewport({width: 1280, height: 860});
    await page.goto(url, {waitUntil: 'load'});
    await page.evaluate(() => window.shadelab.ready.then(() => true));
    page.errors = errors;
    return page;
}

before(async () => {
    const missing = requirements();
    if (missing.length) assert.fail(`the browser test cannot run:\n  ${missing.join('\n  ')}`);
    const require = createRequire(join(sourceDir, 'apps', 'web', 'package.json'));
    const puppeteer = require('puppeteer-core');
    [isolatedUrl, plainUrl] = await Promise.all([startServer(), startServer('--plain')]);
    browser = await puppeteer.launch({
        executablePath: chromium,
        headless: true,
        timeout: 60000,
        userDataDir: join(work, 'profile'),
        // No sandbox (CI runs as root); nothing reaching out of this machine; colours as sRGB so
        // the canvas keeps the bytes it was given.
        args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
               '--disable-background-networking', '--disable-component-update', '--disable-sync',
               '--force-color-profile=srgb'],
    });
});

after(async () => {
    if (browser) {
        const child = browser.process();
        await browser.close().catch(() => {});
        if (child) await stopProcess(child);
    }
    await Promise.all(servers.map(stopProcess));
    rmSync(work, {recursive: true, force: true});
});

test('isolated: the threaded build renders the demo scene exactly as the CLI does', async () => {
    const page = await openPage(isolatedUrl);
    assert.equal(await page.evaluate(() => self.crossOriginIsolated), true);
    await expectCanvasEqualsNative(page);
    const loaded = await workerResources(page);
    assert.ok(loaded.includes('/shadelab-threads.wasm'), `the workers loaded ${loaded.join(', ')}`);
    assert.deepEqual(page.errors, []);
    await page.close();
});

test('plain: the single-threaded build renders a shared link exactly as the CLI does', async () => {
    // The link of a teacher: every value as `shadelab render` takes it, order kept.
    const fragment = '#mesh=sphere:8:16&shading=flat&ks=0.8&shininess=12&size=240x180' +
                     '&light=position=2,3,4%20diffuse=1,0.9,0.8&background=0.1,0.12,0.2';
    const page = await openPage(plainUrl + fragment);
    assert.equal(await page.evaluate(() => self.crossOriginIsolated), false);
    const shown = await expectCanvasEqualsNative(page);
    assert.equal(shown.fragment, fragment, 'the state read from the link writes the same link');
    assert.equal(await page.evaluate(() => location.hash), fragment);
    const loaded = await workerResources(page);
    assert.ok(loaded.includes('/shadelab.wasm'), `the worker loaded ${loaded.join(', ')}`);
    assert.ok(!loaded.includes('/shadelab-threads.wasm'), 'no threaded build without isolation');
    assert.deepEqual(page.errors, []);
    await page.close();
});

test('a slider changes the image and the link', async () => {
    const page = await openPage(isolatedUrl + '#mesh=sphere:16:32&shading=phong&size=200x150&ks=0.2');
    const before = await expectCanvasEqualsNative(page);
    const slider = 'input[type=range][aria-label="ks"]';
    await page.waitForSelector(slider);
    // As a dragged slider does: the value moves, then an input event.
    await page.$eval(slider, (range) => {
        range.value = String(Number(range.min) + 0.9 * (Number(range.max) - Number(range.min)));
        range.dispatchEvent(new Event('input', {bubbles: true}));
    });
    const afterMove = await expectCanvasEqualsNative(page);
    assert.notEqual(afterMove.fragment, before.fragment);
    const ks = fragmentValue(afterMove.fragment, 'ks');
    assert.ok(Number(ks) > 0.2, `ks in the link after the slider moved: ${ks}`);
    assert.equal(await page.evaluate(() => location.hash), afterMove.fragment);
    assert.ok(!Buffer.from(afterMove.native.rgb).equals(Buffer.from(before.native.rgb)),
              'the image changed');
    await page.close();
});

test('a dropped OBJ with its .mtl renders', async () => {
    // An octahedron in two materials, a real file pair as a student drops it.
    const obj = ['mtllib gem.mtl', 'v 1 0 0', 'v -1 0 0', 'v 0 1 0', 'v 0 -1 0', 'v 0 0 1', 'v 0 0 -1',
                 'usemtl warm', 'f 1 3 5', 'f 3 2 5', 'f 2 4 5', 'f 4 1 5',
                 'usemtl cool', 'f 3 1 6', 'f 2 3 6', 'f 4 2 6', 'f 1 4 6', ''].join('\n');
    const mtl = ['newmtl warm', 'Kd 0.9 0.4 0.2', 'Ks 0.5 0.5 0.5', 'Ns 30',
                 'newmtl cool', 'Kd 0.2 0.4 0.9', ''].join('\n');
    const folder = join(work, 'drop');
    mkdirSync(folder, {recursive: true});
    writeFileSync(join(folder, 'gem.obj'), obj);
    writeFileSync(join(folder, 'gem.mtl'), mtl);
    const page = await openPage(isolatedUrl + '#size=220x160&shading=gouraud');
    await expectCanvasEqualsNative(page);
    const before = await page.evaluate(() => window.shadelab.framesRendered);
    await page.evaluate((files) => {
        const transfer = new DataTransfer();
        for (const [name, text] of files) transfer.items.add(new File([text], name));
        const target = document.getElementById('image');
        for (const type of ['dragenter', 'dragover', 'drop'])
            target.dispatchEvent(new DragEvent(type, {dataTransfer: transfer, bubbles: true, cancelable: true}));
    }, [['gem.obj', obj], ['gem.mtl', mtl]]);
    await page.waitForFunction((n) => window.shadelab.framesRendered > n &&
                                      /(^#|&)mesh=gem\.obj(&|$)/.test(window.shadelab.state()),
                               {timeout: 20000}, before);
    await expectCanvasEqualsNative(page, {'gem.obj': join(folder, 'gem.obj')});
    await page.close();
});

test('a click explains the pixel and draws its arrows; the screenshot', async () => {
    const bunny = existsSync(join(webDir, 'files', 'bunny.obj')) ? 'bunny.obj' : 'sphere:32:64';
    const page = await openPage(isolatedUrl + `#mesh=${bunny}&shading=phong&size=640x480&ks=0.4&shininess=24` +
                                '&light=position=3,4,5%20diffuse=1,0.95,0.9');
    const {native} = await expectCanvasEqualsNative(page);
    const overlayInk = () => page.evaluate(() => {
        const overlay = document.getElementById('overlay');
        const data = overlay.getContext('2d').getImageData(0, 0, overlay.width, overlay.height).data;
        let ink = 0;
        for (let i = 3; i < data.length; i += 4) if (data[i] !== 0) ++ink;
        return ink;
    });
    assert.equal(await overlayInk(), 0, 'no arrows before the click');
    // A pixel on the surface: the first one, scanning from the centre, that is not the
    // background's colour (the corner pixel's).
    const at = (x, y) => native.rgb.subarray(3 * (y * native.width + x), 3 * (y * native.width + x) + 3);
    const backgroundColour = Buffer.from(at(0, 0));
    let x = native.width >> 1, y = native.height >> 1;
    while (Buffer.from(at(x, y)).equals(backgroundColour) && y > 0) --y;
    const box = await page.$eval('#image', (canvas) => {
        const r = canvas.getBoundingClientRect();
        return {left: r.left, top: r.top, sx: r.width / canvas.width, sy: r.height / canvas.height};
    });
    await page.mouse.click(box.left + (x + 0.5) * box.sx, box.top + (y + 0.5) * box.sy);
    await page.waitForFunction(() => !document.getElementById('explanation').hidden &&
                                     document.getElementById('explanation-body').textContent !== '',
                               {timeout: 20000});
    const body = await page.$eval('#explanation-body', (node) => node.textContent);
    assert.ok(await page.$('#explanation-body tr.pixel'), `the explanation shows its terms: "${body.slice(0, 200)}"`);
    const pixelRow = await page.$eval('#explanation-body tr.pixel', (row) => row.textContent);
    const shown = Array.from(at(x, y));
    for (const channel of shown)
        assert.ok(pixelRow.includes(String(channel)), `the explanation's pixel row "${pixelRow}" shows ${shown}`);
    assert.ok(await overlayInk() > 100, 'the arrows N, L, R, V are drawn over the image');
    // The module's explanation of the same pixel: the arrows start at it, its pixel is the canvas's.
    const explanation = await page.evaluate((px, py) => window.shadelab.explain(px, py), x, y);
    assert.equal(explanation.hit, true);
    assert.deepEqual(explanation.pixel.slice(0, 3), shown);
    const arrows = new Set(explanation.arrows.map((arrow) => arrow.name[0]));
    for (const name of ['N', 'L', 'V']) assert.ok(arrows.has(name), `an arrow ${name} among ${[...arrows]}`);
    assert.ok(arrows.has('R') || arrows.has('H'), `an arrow R or H among ${[...arrows]}`);
    mkdirSync(artifacts, {recursive: true});
    await page.screenshot({path: join(artifacts, 'page.png')});
    assert.deepEqual(page.errors, []);
    await page.close();
});
