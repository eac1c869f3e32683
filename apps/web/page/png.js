// A PNG of a frame's pixels exactly: RGB when every pixel is opaque (as `shadelab render` writes
// an image without alpha), else RGBA with straight alpha. The canvas's own toBlob goes through
// premultiplied alpha, which rounds the colour of translucent pixels, so it is only the fallback
// for a browser without CompressionStream.

let crcTable = null;

function crc32(bytes) {
    if (!crcTable) {
        crcTable = new Uint32Array(256);
        for (let n = 0; n < 256; ++n) {
            let c = n;
            for (let k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
            crcTable[n] = c >>> 0;
        }
    }
    let c = 0xffffffff;
    for (let i = 0; i < bytes.length; ++i) c = crcTable[(c ^ bytes[i]) & 0xff] ^ (c >>> 8);
    return (c ^ 0xffffffff) >>> 0;
}

function chunk(type, data) {
    const out = new Uint8Array(12 + data.length);
    const view = new DataView(out.buffer);
    view.setUint32(0, data.length);
    for (let i = 0; i < 4; ++i) out[4 + i] = type.charCodeAt(i);
    out.set(data, 8);
    view.setUint32(8 + data.length, crc32(out.subarray(4, 8 + data.length)));
    return out;
}

// Resolves to a Blob of the PNG of width x height RGBA8 pixels (row 0 at the top).
export async function encodePng(width, height, rgba) {
    let opaque = true;
    for (let i = 3; i < rgba.length; i += 4)
        if (rgba[i] !== 255) {
            opaque = false;
            break;
        }
    const channels = opaque ? 3 : 4;
    const stride = width * channels + 1;
    const raw = new Uint8Array(stride * height);  // filter type 0 (none) before each row
    for (let y = 0; y < height; ++y) {
        let at = y * stride + 1;
        for (let x = 0; x < width; ++x) {
            const from = (y * width + x) * 4;
            raw[at++] = rgba[from];
            raw[at++] = rgba[from + 1];
            raw[at++] = rgba[from + 2];
            if (!opaque) raw[at++] = rgba[from + 3];
        }
    }
    // CompressionStream('deflate') is the zlib format PNG's IDAT holds.
    const zlib = new Uint8Array(await new Response(new Blob([raw]).stream().pipeThrough(new CompressionStream('deflate'))).arrayBuffer());
    const header = new Uint8Array(13);
    const view = new DataView(header.buffer);
    view.setUint32(0, width);
    view.setUint32(4, height);
    header[8] = 8;                    // bits per channel
    header[9] = opaque ? 2 : 6;       // RGB or RGBA
    const signature = new Uint8Array([137, 80, 78, 71, 13, 10, 26, 10]);
    return new Blob([signature, chunk('IHDR', header), chunk('IDAT', zlib), chunk('IEND', new Uint8Array(0))],
                    {type: 'image/png'});
}

export const canEncodePng = typeof CompressionStream === 'function';
