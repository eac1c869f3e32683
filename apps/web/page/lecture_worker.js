// A Web Worker for the exercises (exercises.js): it holds its own single-threaded module
// (shadelab.js) for the lecture's functions of apps/web/module/lecture_bindings.cpp, so that the
// exercises use the C++ reader and score of the viewer and the tests without a request type in
// the page's renderer (worker.js), and a score never waits behind a frame.
//   {type:'exercise', id, text, path} -> {type:'exercise', id, exercise}  (exerciseJson's object)
//   {type:'score', id, target, attempt, width, height} (RGBA ArrayBuffers)
//       -> {type:'score', id, score (imageScoreJson's object), difference (RGBA ArrayBuffer)}
//   any failure -> {type:'error', id, message}
/* eslint-env worker */
'use strict';

let ready = null;

function load() {
    const base = new URL('./', self.location.href).href;
    const options = {locateFile: (path) => base + path, print: () => {}, printErr: () => {}};
    importScripts(base + 'shadelab.js');
    return self.createShadelab(options);
}

async function handle(message) {
    const module = await (ready ||= load());
    const {type, id} = message;
    if (type === 'exercise') {
        const exercise = JSON.parse(module.exerciseTextJson(message.text, message.path));
        self.postMessage({type, id, exercise});
    } else if (type === 'score') {
        const out = module.scoreFrames(new Uint8Array(message.target), new Uint8Array(message.attempt),
                                       message.width, message.height);
        const difference = out.difference;
        self.postMessage({type, id, score: JSON.parse(out.score), difference: difference.buffer},
                         [difference.buffer]);
    } else {
        throw new Error(`unknown request '${type}'`);
    }
}

self.onmessage = (event) => {
    const message = event.data;
    handle(message).catch((error) => {
        self.postMessage({type: 'error', id: message.id, message: String(error && error.message || error)});
    });
};
