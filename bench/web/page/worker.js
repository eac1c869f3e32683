// The benchmark's worker: loads the single-threaded module, or the threaded one where the page
// is cross-origin isolated and asks for it, and renders frames for bench.js.
let module = null;

async function init(m) {
  const started = performance.now();
  const threaded = Boolean(m.threaded && self.crossOriginIsolated);
  const dir = new URL(threaded ? 'mt/' : 'st/', self.location.href).href;
  importScripts(dir + 'shadelab_bench.js');
  module = await createShadelabBench({
    locateFile: (path) => dir + path,
    mainScriptUrlOrBlob: dir + 'shadelab_bench.js',
  });
  module.FS.mkdir('/files');
  for (const file of m.files) {
    const response = await fetch(file);
    module.FS.writeFile('/' + file, new Uint8Array(await response.arrayBuffer()));
  }
  return { type: 'ready', id: m.id, threaded, threads: navigator.hardwareConcurrency,
           initMs: performance.now() - started };
}

function render(m) {
  const text = m.args.join('\n');
  const size = module.lengthBytesUTF8(text) + 1;
  const at = module._malloc(size);
  module.stringToUTF8(text, at, size);
  const rgba = module._sl_render(at);
  module._free(at);
  if (!rgba) return { type: 'error', id: m.id, message: module.UTF8ToString(module._sl_error()) };
  const width = module._sl_width(), height = module._sl_height();
  // A copy in an ordinary buffer (the module's memory may be shared), handed over, not copied.
  const pixels = module.HEAPU8.slice(rgba, rgba + width * height * 4).buffer;
  return { type: 'frame', id: m.id, width, height, pixels, ms: module._sl_ms() };
}

self.onmessage = async (event) => {
  const m = event.data;
  try {
    const reply = m.type === 'init' ? await init(m) : render(m);
    self.postMessage(reply, reply.pixels ? [reply.pixels] : []);
  } catch (e) {
    self.postMessage({ type: 'error', id: m.id, message: String(e && e.stack || e) });
  }
};
