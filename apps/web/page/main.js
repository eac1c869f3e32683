// The page: one state (state.js, the `shadelab render` options, kept in the URL fragment), the
// worker that renders it (worker.js), the panel made from the parameter table (panel.js), the
// camera on the image (camera.js) and a pixel's explanation (explain.js). Renders go one at a
// time: while one is in flight the state may change many times, and only the newest is sent
// when it returns, so a moving slider never queues up frames and the page never waits.
//
// The other views (Lecture figures: gallery.js, Exercises: exercises.js) are modules with
// `export function mount(container, api)`, mounted when they are there; api is `page` below.
import {State, isPrimitive} from './state.js';
import {Panel, rowName} from './panel.js';
import {CameraControl} from './camera.js';
import {drawArrows, showExplanation} from './explain.js';
import {canEncodePng, encodePng} from './png.js';

const $ = (id) => document.getElementById(id);

const canvas = $('image');
const overlay = $('overlay');
const statusLine = $('status');
const context = canvas.getContext('2d', {alpha: true});

// Removes every camera row from s: the camera framed on the objects again.
function clearCamera(s) {
    for (const row of page.table || []) if (row.table === 'camera' && row.flag) s.remove(rowName(row));
}

// ---------------------------------------------------------------- the worker

class WorkerClient {
    constructor(url) {
        this.worker = new Worker(url);
        this.nextId = 1;
        this.pending = new Map();
        this.worker.onmessage = (event) => this.receive(event.data);
        this.worker.onerror = (event) => {
            const message = event.message || 'the renderer could not start';
            for (const {reject} of this.pending.values()) reject(new Error(message));
            this.pending.clear();
            setStatus(message, true);
        };
    }

    request(message, transfer) {
        const id = this.nextId++;
        return new Promise((resolve, reject) => {
            this.pending.set(id, {resolve, reject});
            this.worker.postMessage({...message, id}, transfer || []);
        });
    }

    receive(reply) {
        const waiter = this.pending.get(reply.id);
        if (!waiter) return;
        this.pending.delete(reply.id);
        if (reply.type === 'error') waiter.reject(new Error(reply.message));
        else waiter.resolve(reply);
    }
}

const worker = new WorkerClient(new URL('worker.js', import.meta.url));

// ---------------------------------------------------------------- the state

let state = State.fromFragment(location.hash);
let generation = 0;          // counts the state's changes
let lastSource = null;       // the control whose edit made the current state
let panel = null;
const stateListeners = [];

function setStatus(text, isError = false) {
    statusLine.textContent = text;
    statusLine.classList.toggle('is-error', isError);
}

// Makes next the state: the URL, the panel and the image follow.
function commit(next, source = null) {
    state = next;
    ++generation;
    lastSource = source;
    scheduleUrl();
    syncFileRow();
    if (panel) panel.refresh();
    for (const listener of stateListeners) listener(state);
    requestRender();
}

// The address follows the state, at most every kUrlIntervalMs (the last change always lands):
// browsers ignore replaceState called for every step of a slider.
const kUrlIntervalMs = 200;
let urlTimer = null;
let urlWritten = 0;
function writeUrl() {
    urlTimer = null;
    urlWritten = performance.now();
    const url = `${location.pathname}${location.search}${state.toFragment()}`;
    if (`${location.pathname}${location.search}${location.hash}` !== url) history.replaceState(null, '', url);
}
function scheduleUrl() {
    if (urlTimer !== null) return;
    const wait = urlWritten + kUrlIntervalMs - performance.now();
    if (wait <= 0) writeUrl();
    else urlTimer = setTimeout(writeUrl, wait);
}

// Applies edit(state copy) and makes it the state; source names the control, for errors.
function change(edit, source = null) {
    const next = state.clone();
    edit(next);
    commit(next, source);
}

window.addEventListener('hashchange', () => {
    if (location.hash !== state.toFragment()) commit(State.fromFragment(location.hash));
});

// ---------------------------------------------------------------- rendering

let ready = false;
let inFlight = false;
let renderedGeneration = -1;
let framesRendered = 0;
let lastFrame = null;
let lastGoodArgs = [];       // the args of the image shown
const frameWaiters = [];     // {generation, resolve, reject}
const frameTimes = [];       // when recent frames arrived, for the rate

function requestRender() {
    if (ready && !inFlight) pump();
}

async function pump() {
    while (ready && renderedGeneration !== generation) {
        inFlight = true;
        const forGeneration = generation;
        const fragment = state.toFragment();
        const source = lastSource;
        const sent = performance.now();
        const args = state.toArgs();
        try {
            const frame = await worker.request({type: 'render', args});
            showFrame(frame, fragment, performance.now() - sent);
            lastGoodArgs = args;
            if (panel) panel.clearErrors();
            $('mesh-error').hidden = true;
            settleWaiters(forGeneration, null);
        } catch (error) {
            showError(source, error.message);
            settleWaiters(forGeneration, error);
        }
        renderedGeneration = forGeneration;
        inFlight = false;
    }
    afterSettled();
}

function settleWaiters(forGeneration, error) {
    for (let i = frameWaiters.length - 1; i >= 0; --i) {
        const waiter = frameWaiters[i];
        if (waiter.generation > forGeneration) continue;
        frameWaiters.splice(i, 1);
        // A state overtaken by a newer one is done when the newer one is.
        if (error && waiter.generation === forGeneration) waiter.reject(error);
        else waiter.resolve(lastFrame);
    }
}

function showFrame(frame, fragment, roundTripMs) {
    const {width, height} = frame;
    const pixels = new Uint8ClampedArray(frame.pixels);
    if (canvas.width !== width || canvas.height !== height) {
        canvas.width = width;
        canvas.height = height;
        fitImage();
    }
    context.putImageData(new ImageData(pixels, width, height), 0, 0);
    ++framesRendered;
    lastFrame = {width, height, pixels, ms: frame.ms, roundTripMs, fragment};
    const now = performance.now();
    frameTimes.push(now);
    while (frameTimes.length && now - frameTimes[0] > 1000) frameTimes.shift();
    const rate = frameTimes.length > 2 ? ` \u00b7 ${frameTimes.length} fps` : '';
    setStatus(`${width}\u00d7${height} \u00b7 render ${frame.ms.toFixed(1)} ms \u00b7 frame ${roundTripMs.toFixed(1)} ms${rate}` +
              ` \u00b7 ${threadsText}`);
    if (explained) showArrows(null);  // stale until explained again
}

let threadsText = '';

// The image is shown pixel for pixel: scaled down when the stage is narrower than it, and a
// small image (a lecture figure) up by a whole factor of at most kMaxZoom, always without
// smoothing (image-rendering: pixelated), so every image pixel stays one colour.
const kMaxZoom = 4;
function fitImage() {
    const room = $('viewport').clientWidth;
    const roomHeight = Math.max(200, window.innerHeight * 0.8);
    const scale = canvas.width > room ? room / canvas.width
        : Math.max(1, Math.min(kMaxZoom, Math.floor(room / canvas.width), Math.floor(roomHeight / canvas.height)));
    const width = `${canvas.width * scale}px`, height = `${canvas.height * scale}px`;
    for (const c of [canvas, overlay]) {
        c.style.width = width;
        c.style.height = height;
    }
    // The overlay at the screen's resolution (explain.js drawArrows).
    const dpr = window.devicePixelRatio || 1;
    overlay.width = Math.round(canvas.width * scale * dpr);
    overlay.height = Math.round(canvas.height * scale * dpr);
    showArrows(shownExplanation);
    $('image-wrap').style.width = width;
    $('image-wrap').style.height = height;
}
new ResizeObserver(() => fitImage()).observe($('viewport'));
window.addEventListener('resize', () => fitImage());

function showError(source, message) {
    setStatus('error: the image is the last one that rendered', true);
    const mesh = state.get('mesh'), scene = state.get('scene');
    const names = [mesh, scene].filter(Boolean);
    if (names.some((name) => message.startsWith(`${name}:`) || message.startsWith(`/files/${name}:`)) || source === 'mesh') {
        $('mesh-error').textContent = message;
        $('mesh-error').hidden = false;
        return;
    }
    if (panel) panel.showError(source, message);
    else setStatus(message, true);
}

// When nothing is left to render: explain the pinned pixel again, and read the scene's values
// for the panel.
let resolvedFragment = null;
let explained = null;        // [x, y] of the pixel explained, while its box is open
async function afterSettled() {
    if (explained) explainPixel(...explained, false);
    const fragment = state.toFragment();
    if (panel && fragment !== resolvedFragment) {
        resolvedFragment = fragment;
        try {
            const reply = await worker.request({type: 'sceneText', args: state.toArgs()});
            if (state.toFragment() === fragment) panel.setResolved(reply.text);
        } catch {
            // The render's error is already shown.
        }
    }
}

// ---------------------------------------------------------------- camera

const pendingMove = {op: null, dx: 0, dy: 0};
let moving = false;

function moveCamera(op, dx, dy) {
    if (pendingMove.op && pendingMove.op !== op) flushMove();
    pendingMove.op = op;
    pendingMove.dx += dx;
    pendingMove.dy += dy;
    if (!moving) flushMove();
}

async function flushMove() {
    if (!ready || !pendingMove.op) return;
    const {op, dx, dy} = pendingMove;
    pendingMove.op = null;
    pendingMove.dx = pendingMove.dy = 0;
    moving = true;
    try {
        const reply = await worker.request({type: 'moveCamera', args: state.toArgs(), op, dx, dy, height: canvas.height});
        change((s) => {
            // null: an option the moved camera replaces (the automatic camera's azimuth...).
            for (const [key, value] of Object.entries(reply.options))
                if (value === null) s.remove(key);
                else s.set(key, String(value));
        }, 'camera');
    } catch (error) {
        showError('camera', error.message);
    }
    moving = false;
    if (pendingMove.op) flushMove();
}

// The camera of the image shown (an orbit by nothing), for placing a new light: the last state
// that rendered, as the current one may be in error.
async function requestEye() {
    try {
        const reply = await worker.request({type: 'moveCamera', args: lastGoodArgs, op: 'orbit', dx: 0, dy: 0, height: canvas.height});
        return reply.options;
    } catch {
        return {};
    }
}

// ---------------------------------------------------------------- explain

let shownExplanation = null;
function showArrows(explanation) {
    shownExplanation = explanation;
    drawArrows(overlay, explanation, canvas.width);
}

async function explainPixel(x, y, reveal = true) {
    if (!ready || x < 0 || y < 0 || x >= canvas.width || y >= canvas.height) return null;
    explained = [x, y];
    const fragment = state.toFragment();
    try {
        const reply = await worker.request({type: 'explain', args: state.toArgs(), x, y});
        if (state.toFragment() !== fragment || !explained) return reply.explanation;
        $('explanation').hidden = false;
        showExplanation($('explanation-body'), reply.explanation);
        showArrows(reply.explanation);
        if (reveal && window.matchMedia('(max-width: 800px)').matches)
            $('explanation').scrollIntoView({behavior: 'smooth', block: 'nearest'});
        return reply.explanation;
    } catch (error) {
        $('explanation').hidden = false;
        $('explanation-body').textContent = error.message;
        showArrows(null);
        return null;
    }
}

$('explain-close').addEventListener('click', () => {
    explained = null;
    $('explanation').hidden = true;
    showArrows(null);
    canvas.focus();
});

new CameraControl(canvas, {move: moveCamera, explain: (x, y) => explainPixel(x, y)});

// The viewer's keys: 1 2 3 shading, r the camera back to the framed one.
canvas.addEventListener('keydown', (e) => {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const shading = {1: 'flat', 2: 'gouraud', 3: 'phong'}[e.key];
    if (shading) change((s) => s.set('shading', shading), 'shading');
    else if (e.key === 'r') change(clearCamera, 'camera');
    else if (e.key === 'Escape') $('explain-close').click();
});

// ---------------------------------------------------------------- files

function syncFileRow() {
    const mesh = state.get('mesh');
    const input = $('mesh-input');
    if (document.activeElement !== input) input.value = mesh ?? '';
    const scene = state.get('scene');
    $('scene-row').hidden = scene === undefined;
    $('scene-name').textContent = scene ?? '';
    input.placeholder = scene ? 'the scene\u2019s objects' : 'demo scene';
}

// A new mesh or scene: the camera of the old one means nothing for it.
function setModel(edit) {
    change((s) => {
        edit(s);
        clearCamera(s);
    }, 'mesh');
}

// A mesh (file or primitive), or a scene file (.toml) in its place.
$('mesh-input').addEventListener('change', () => {
    const value = $('mesh-input').value.trim();
    if (value.toLowerCase().endsWith('.toml')) setModel((s) => { s.remove('mesh'); s.set('scene', value); });
    else setModel((s) => (value ? s.set('mesh', value) : s.remove('mesh')));
});

// The site's files (files/index.json, written by build_web.sh) as suggestions for the mesh box.
async function listSiteFiles() {
    try {
        const response = await fetch(new URL('files/index.json', location.href));
        if (!response.ok) return;
        const names = await response.json();
        const list = $('mesh-choices');
        for (const name of names)
            if (/\.(obj|ply|stl|off|toml)$/i.test(name) && !/\.sheet\.toml$/i.test(name))
                list.append(Object.assign(document.createElement('option'), {value: name}));
    } catch {
        // No list: the primitives are still offered.
    }
}
$('scene-reset').addEventListener('click', () => setModel((s) => s.remove('scene')));

const kMeshExtensions = ['.obj', '.ply', '.stl', '.off'];
const extension = (name) => name.slice(name.lastIndexOf('.')).toLowerCase();

// Writes the files into the module's /files/ and opens the scene among them, else the first
// mesh (a .mtl goes along with its OBJ).
async function openFiles(fileList) {
    const files = [...fileList];
    if (!files.length || !ready) return;
    setStatus(`reading ${files.map((f) => f.name).join(', ')}\u2026`);
    try {
        for (const file of files) {
            const bytes = await file.arrayBuffer();
            await worker.request({type: 'writeFile', path: file.name, bytes}, [bytes]);
        }
    } catch (error) {
        showError('mesh', error.message);
        return;
    }
    const scene = files.find((f) => extension(f.name) === '.toml');
    const mesh = files.find((f) => kMeshExtensions.includes(extension(f.name)));
    if (scene) setModel((s) => { s.remove('mesh'); s.set('scene', scene.name); });
    else if (mesh) setModel((s) => s.set('mesh', mesh.name));
    else {
        // A .mtl alone: the mesh that names it renders again with it.
        change(() => {}, 'mesh');
        requestRender();
    }
}

$('open-button').addEventListener('click', () => $('open-input').click());
$('open-input').addEventListener('change', () => {
    openFiles($('open-input').files);
    $('open-input').value = '';
});

let dragDepth = 0;
document.addEventListener('dragenter', (e) => {
    if (![...(e.dataTransfer?.types || [])].includes('Files')) return;
    ++dragDepth;
    $('drop-hint').hidden = false;
});
document.addEventListener('dragleave', () => {
    if (--dragDepth <= 0) {
        dragDepth = 0;
        $('drop-hint').hidden = true;
    }
});
document.addEventListener('dragover', (e) => e.preventDefault());
document.addEventListener('drop', (e) => {
    e.preventDefault();
    dragDepth = 0;
    $('drop-hint').hidden = true;
    if (e.dataTransfer?.files?.length) openFiles(e.dataTransfer.files);
});

function download(blob, name) {
    const url = URL.createObjectURL(blob);
    const link = document.createElement('a');
    link.href = url;
    link.download = name;
    document.body.append(link);
    link.click();
    link.remove();
    setTimeout(() => URL.revokeObjectURL(url), 10000);
}

function baseName() {
    const model = state.get('scene') || state.get('mesh') || 'demo';
    return model.replace(/^.*\//, '').replace(/\.[a-z]+$/i, '').replace(/[^A-Za-z0-9_-]+/g, '_') || 'shadelab';
}

$('save-scene').addEventListener('click', async () => {
    try {
        const reply = await worker.request({type: 'sceneText', args: state.toArgs()});
        download(new Blob([reply.text], {type: 'application/toml'}), `${baseName()}.toml`);
    } catch (error) {
        showError(lastSource, error.message);
    }
});

// The frame's pixels as they are, the PNG `shadelab render` writes for the state.
async function pngOfLastFrame() {
    if (!lastFrame) return null;
    if (canEncodePng) return encodePng(lastFrame.width, lastFrame.height, lastFrame.pixels);
    return new Promise((resolve) => canvas.toBlob(resolve, 'image/png'));
}

$('save-png').addEventListener('click', async () => {
    const blob = await pngOfLastFrame();
    if (blob) download(blob, `${baseName()}.png`);
});

$('copy-link').addEventListener('click', async () => {
    const button = $('copy-link');
    try {
        writeUrl();
        await navigator.clipboard.writeText(location.href);
        button.textContent = 'Copied';
    } catch {
        window.prompt('The link to this state:', location.href);  // no clipboard (plain http)
    }
    setTimeout(() => { button.textContent = 'Copy link'; }, 1500);
});

$('reset-all').addEventListener('click', () => {
    change((s) => { s.pairs = s.pairs.filter((p) => p.name === 'mesh' || p.name === 'scene'); }, null);
});

// ---------------------------------------------------------------- figures and other views

// Shows a lecture figure: its state, title and caption, and its parameter under a slider.
// slider: {name (a flag without dashes), label, min, max, step, value, apply(state, text)?}
// (apply, when given, writes the value, e.g. into a light's text).
function showFigure({fragment, title = '', caption = '', slider = null}) {
    commit(State.fromFragment(fragment || ''));
    $('figure-box').hidden = false;
    $('figure-title').textContent = title;
    $('figure-caption').textContent = caption;
    const row = $('figure-slider-row');
    row.hidden = !slider;
    if (!slider) return;
    const input = $('figure-slider');
    $('figure-slider-label').textContent = slider.label || slider.name;
    input.min = slider.min;
    input.max = slider.max;
    input.step = slider.step || 'any';
    input.value = slider.value ?? state.get(slider.name) ?? slider.min;
    $('figure-slider-value').textContent = input.value;
    input.oninput = () => {
        const text = String(Number(Number(input.value).toPrecision(4)));
        $('figure-slider-value').textContent = text;
        change((s) => (slider.apply ? slider.apply(s, text) : s.set(slider.name, text)), slider.name);
    };
}

function hideFigure() {
    $('figure-box').hidden = true;
}

function selectView(name) {
    for (const tab of document.querySelectorAll('.tabs [role=tab]')) {
        const on = tab.dataset.view === name;
        tab.setAttribute('aria-selected', String(on));
        tab.tabIndex = on ? 0 : -1;
        $(tab.getAttribute('aria-controls')).hidden = !on;
    }
    if (name === 'explore') hideFigure();
    for (const listener of viewListeners) listener(name);
}
const viewListeners = [];

for (const tab of document.querySelectorAll('.tabs [role=tab]')) {
    tab.addEventListener('click', () => selectView(tab.dataset.view));
    tab.addEventListener('keydown', (e) => {
        if (e.key !== 'ArrowRight' && e.key !== 'ArrowLeft') return;
        const tabs = [...document.querySelectorAll('.tabs [role=tab]:not([hidden])')];
        const next = tabs[(tabs.indexOf(tab) + (e.key === 'ArrowRight' ? 1 : tabs.length - 1)) % tabs.length];
        next.focus();
        next.click();
    });
}

// Renders args apart from the page's state (an exercise's target): resolves to the frame.
function renderArgs(args) {
    return worker.request({type: 'render', args});
}

// Draws a frame (from renderArgs) on a canvas of its own, pixel for pixel.
function drawFrame(target, frame) {
    target.width = frame.width;
    target.height = frame.height;
    target.getContext('2d').putImageData(new ImageData(new Uint8ClampedArray(frame.pixels), frame.width, frame.height), 0, 0);
}

// What gallery.js and exercises.js are given.
export const page = {
    table: null,                                  // the parameter table's rows, once ready
    state: () => state.clone(),                   // a copy of the State
    fragment: () => state.toFragment(),
    setState: (fragment) => commit(State.fromFragment(fragment)),
    change,                                       // change(edit(state), source)
    onStateChange: (listener) => stateListeners.push(listener),
    onViewChange: (listener) => viewListeners.push(listener),
    selectView,
    showFigure,
    hideFigure,
    request: (message, transfer) => worker.request(message, transfer),
    renderArgs,
    drawFrame,
    extraArea: $('view-extra'),                   // room under the image (targets, scores)
    ready: null,
    State,
};

async function mountView(name, file) {
    try {
        const view = await import(file);
        if (typeof view.mount !== 'function') return;
        $(`tab-${name}`).hidden = false;
        await view.mount($(`view-${name}`), page);
    } catch (error) {
        if (!/Failed to fetch|Importing a module|error loading|404/i.test(String(error))) console.error(error);
    }
}

// ---------------------------------------------------------------- start

// ?threads=off asks for the single-threaded build even when the page is isolated.
const wantThreads = new URLSearchParams(location.search).get('threads') !== 'off';

const readyPromise = worker.request({type: 'init', threaded: wantThreads}).then((reply) => {
    page.table = reply.table;
    threadsText = reply.threaded ? `${reply.threads} threads` : 'single-threaded';
    panel = new Panel($('panel'), {get state() { return state; }, change, requestEye}, reply.table,
                      {threaded: reply.threaded});
    addSizeFit();
    ready = true;
    syncFileRow();
    requestRender();
    listSiteFiles();
    mountView('figures', './gallery.js');
    mountView('exercises', './exercises.js');
    return reply;
}, (error) => {
    setStatus(`the renderer could not start: ${error.message}`, true);
    throw error;
});
page.ready = readyPromise;

// "fit" beside the size: the image as large as the stage shows it 1:1 (device pixels not
// counted, so a phone renders what it shows).
function addSizeFit() {
    const control = panel.controls.get('size');
    if (!control) return;
    const fit = document.createElement('button');
    fit.type = 'button';
    fit.className = 'small';
    fit.textContent = 'fit';
    fit.title = 'the size that fills the image area';
    fit.addEventListener('click', () => {
        const width = Math.max(16, Math.floor($('viewport').clientWidth));
        const height = Math.max(16, Math.floor(Math.min(window.innerHeight * 0.8, width * 0.75)));
        change((s) => s.set('size', `${width}x${height}`), 'size');
    });
    const box = document.createElement('span');
    box.className = 'size-box';
    control.widget.node.replaceWith(box);
    box.append(control.widget.node, fit);
}

syncFileRow();

// For the browser test and the benchmark (spec.md): the state as its fragment, a state set from
// one (resolves with the frame once it is shown, rejects with the module's message), the last
// frame's pixels and times, and how many frames have been shown.
window.shadelab = {
    state: () => state.toFragment(),
    setState(fragment) {
        commit(State.fromFragment(fragment));
        const wanted = generation;
        return new Promise((resolve, reject) => frameWaiters.push({generation: wanted, resolve, reject}));
    },
    explain: (x, y) => explainPixel(x, y, false),
    png: pngOfLastFrame,  // resolves with the Blob that Save PNG downloads
    get lastFrame() { return lastFrame; },
    get framesRendered() { return framesRendered; },
    ready: readyPromise,
    page,
};
