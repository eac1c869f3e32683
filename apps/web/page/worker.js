// The Web Worker that holds the WebAssembly module (apps/web/module: class Session) so that the
// page never waits on a render. It loads the single-threaded build, or the pthreads build when the
// page is cross-origin isolated (SharedArrayBuffer needs it) and the page did not ask otherwise.
// Protocol (spec.md "Worker protocol"): every request has an id; the reply carries it, or is
// {type:'error', id, message} with the module's message (the CLI's text).
//
// Files live in the module's file system under /files/, the working folder, so a state's
// `mesh=bunny.obj` and a scene file's relative mesh paths name them as they are. A file that is
// not there yet is fetched from the site's files/ folder before the module is asked; what a
// scene or an OBJ refers to (its meshes, its mtllib) is fetched with it.
/* eslint-env worker */
'use strict';

let module = null;
let session = null;
// Site files already fetched (or known absent), so each is asked for once.
const fetched = new Map();

function post(message, transfer) {
    self.postMessage(message, transfer || []);
}

// The module's factory under whichever name the build gives it (MODULARIZE with an
// EXPORT_NAME, or a plain Module global).
function moduleFactory() {
    for (const name of ['createShadelab', 'createShadelabModule', 'Shadelab', 'ShadelabModule'])
        if (typeof self[name] === 'function') return self[name];
    return null;
}

async function loadModule(threaded) {
    const script = threaded ? 'shadelab-threads.js' : 'shadelab.js';
    const base = new URL('./', self.location.href).href;
    const options = {
        locateFile: (path) => base + path,
        // The pthreads build starts its own workers from this script.
        mainScriptUrlOrBlob: base + script,
        print: () => {},
        printErr: (text) => console.warn('shadelab:', text),
    };
    if (typeof self.Module === 'undefined') self.Module = options;
    importScripts(base + script);
    const factory = moduleFactory();
    if (factory) return factory(options);
    // Not modularized: the script filled in the global Module and calls onRuntimeInitialized.
    const m = self.Module;
    if (m.Session) return m;
    return new Promise((resolve) => {
        m.onRuntimeInitialized = () => resolve(m);
    });
}

// A JS array of strings as the std::vector<std::string> the bindings take (a registered
// VectorString), or as the array itself when the bindings take a JS array.
function toVector(args) {
    if (!module.VectorString) return args;
    const vector = new module.VectorString();
    for (const arg of args) vector.push_back(String(arg));
    return vector;
}

function call(method, args, ...rest) {
    if (typeof session[method] !== 'function') throw new Error(`this build of the module has no ${method}`);
    const vector = toVector(args);
    try {
        return session[method](vector, ...rest);
    } finally {
        if (vector !== args && vector.delete) vector.delete();
    }
}

// The message of what the module threw: an embind-translated Error, a std::exception pointer
// (a number, read through getExceptionMessage when the build exports it), or anything else.
function errorText(error) {
    if (typeof error === 'number' && module && module.getExceptionMessage) {
        const message = module.getExceptionMessage(error);
        return Array.isArray(message) ? message.filter(Boolean).join(': ') : String(message);
    }
    if (error && error.message) return error.message;
    return String(error);
}

function fsExists(path) {
    try {
        module.FS.stat(path);
        return true;
    } catch {
        return false;
    }
}

function writeFile(path, bytes) {
    const full = path.startsWith('/') ? path : `/files/${path}`;
    const folder = full.slice(0, full.lastIndexOf('/'));
    let at = '';
    for (const part of folder.split('/').filter(Boolean)) {
        at += `/${part}`;
        if (!fsExists(at)) module.FS.mkdir(at);
    }
    module.FS.writeFile(full, bytes);
    fetched.set(full, true);
    return full;
}

// Fetches files/PATH of the site into /files/PATH, unless it is there (dropped or fetched).
// Returns whether the file is there now. A file the site does not have is left for the module
// to report, in its own words.
async function ensureSiteFile(path) {
    if (!path || path.includes('..') || /^[a-z]+:\/\//i.test(path)) return false;
    const full = path.startsWith('/') ? path : `/files/${path}`;
    if (fsExists(full)) return true;
    if (fetched.has(full)) return false;
    fetched.set(full, false);
    if (!full.startsWith('/files/')) return false;
    try {
        const response = await fetch(new URL(`files/${full.slice(7)}`, new URL('./', self.location.href)));
        if (!response.ok) return false;
        const bytes = new Uint8Array(await response.arrayBuffer());
        writeFile(full, bytes);
        await ensureReferences(full, bytes);
        return true;
    } catch {
        return false;
    }
}

// What a file names that must be loaded with it: an OBJ's mtllib files, a scene file's meshes.
async function ensureReferences(full, bytes) {
    const folder = full.slice(0, full.lastIndexOf('/') + 1);
    const lower = full.toLowerCase();
    const names = [];
    if (lower.endsWith('.obj')) {
        const text = new TextDecoder().decode(bytes.subarray(0, Math.min(bytes.length, 1 << 20)));
        for (const match of text.matchAll(/^[ \t]*mtllib[ \t]+(.+?)[ \t]*$/gm))
            names.push(...match[1].split(/[ \t]+/));
    } else if (lower.endsWith('.toml')) {
        const text = new TextDecoder().decode(bytes);
        for (const match of text.matchAll(/^[ \t]*mesh[ \t]*=[ \t]*"([^"]+)"/gm))
            names.push(match[1]);
    }
    for (const name of names) {
        if (name.startsWith('/') || name.split(':')[0].match(/^(sphere|cube|plane|torus)$/)) continue;
        await ensureSiteFile(normalise(folder + name));
    }
}

function normalise(path) {
    const parts = [];
    for (const part of path.split('/')) {
        if (part === '..') parts.pop();
        else if (part !== '.' && part !== '') parts.push(part);
    }
    return `/${parts.join('/')}`;
}

// The files the args name (MESH and --scene), fetched before the module runs.
async function ensureArgs(args) {
    for (let i = 0; i < args.length; ++i) {
        const arg = args[i];
        if (arg === '--scene' && i + 1 < args.length) {
            await ensureSiteFile(args[++i]);
        } else if (arg.startsWith('--')) {
            // A flag's value never names a mesh; bare flags (--srgb) have none.
            if (i + 1 < args.length && !args[i + 1].startsWith('--') && !isBareFlag(arg)) ++i;
        } else if (!/^(sphere|cube|plane|torus)(:|$)/.test(arg)) {
            await ensureSiteFile(arg);
        }
    }
}

const bareFlags = new Set();
function isBareFlag(flag) {
    return bareFlags.has(flag);
}

// Runs fn(); when the module could not open a file that the site has ("x.obj: cannot open"),
// fetches it and runs fn again (a scene's mesh under a name the scan above did not see).
async function withFiles(args, fn) {
    await ensureArgs(args);
    for (let attempt = 0; ; ++attempt) {
        try {
            return fn();
        } catch (error) {
            const message = errorText(error);
            const missing = message.match(/^(.+?): cannot (open|read)/);
            if (attempt < 8 && missing && (await ensureSiteFile(missing[1]))) continue;
            throw new Error(message);
        }
    }
}

function frameMessage(id, frame) {
    const width = frame.width, height = frame.height;
    // The pixels are a view of the module's memory (or a vector): copy them out, then hand
    // the copy over without another copy.
    let pixels;
    const rgba = frame.pixels || frame.rgba;
    if (rgba && ArrayBuffer.isView(rgba)) {
        pixels = new Uint8Array(rgba.length);
        pixels.set(rgba);
    } else if (rgba && typeof rgba.size === 'function') {
        const n = rgba.size();
        pixels = new Uint8Array(n);
        for (let i = 0; i < n; ++i) pixels[i] = rgba.get(i);
        rgba.delete && rgba.delete();
    } else {
        throw new Error('the module returned a frame without pixels');
    }
    const ms = frame.ms;
    if (frame.delete) frame.delete();
    return [{type: 'frame', id, width, height, pixels: pixels.buffer, ms}, [pixels.buffer]];
}

async function handle(message) {
    const {type, id} = message;
    switch (type) {
        case 'init': {
            const threaded = message.threaded !== false && self.crossOriginIsolated === true;
            module = await loadModule(threaded);
            if (!fsExists('/files')) module.FS.mkdir('/files');
            module.FS.chdir('/files');
            session = new module.Session();
            const tableJson = module.parameterTable ? module.parameterTable() : module.Session.parameterTable();
            const table = JSON.parse(tableJson);
            for (const row of table) if (row.bareFlag && row.flag) bareFlags.add(row.flag);
            const threads = threaded ? (self.navigator.hardwareConcurrency || 1) : 1;
            post({type: 'ready', id, table, threaded, threads});
            return;
        }
        case 'writeFile': {
            const path = writeFile(message.path, new Uint8Array(message.bytes));
            await ensureReferences(path, new Uint8Array(message.bytes));
            post({type: 'written', id, path: message.path});
            return;
        }
        case 'render': {
            const frame = await withFiles(message.args, () => call('render', message.args));
            const [reply, transfer] = frameMessage(id, frame);
            post(reply, transfer);
            return;
        }
        case 'explain': {
            const text = await withFiles(message.args,
                                         () => call('explain', message.args, message.x, message.y));
            post({type: 'explanation', id, explanation: JSON.parse(text)});
            return;
        }
        case 'sceneText': {
            const text = await withFiles(message.args, () => call('sceneText', message.args));
            post({type: 'sceneText', id, text});
            return;
        }
        case 'moveCamera': {
            const text = await withFiles(message.args, () => call('moveCamera', message.args,
                message.op, message.dx, message.dy, message.height));
            post({type: 'camera', id, options: JSON.parse(text)});
            return;
        }
        default:
            throw new Error(`unknown request '${type}'`);
    }
}

// One request at a time, in the order they came: a render waits for the file written before it.
let queue = Promise.resolve();
self.onmessage = (event) => {
    const message = event.data;
    queue = queue.then(() => handle(message)).catch((error) => {
        post({type: 'error', id: message.id, request: message.type, message: errorText(error)});
    });
};
