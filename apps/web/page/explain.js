// A pixel explained (src/shadelab/explain, the JSON of `shadelab explain --json`): the terms of
//   I = I_a k_a O + sum over lights of f_att (I_d k_d O (N.L) + I_s k_s O_s (R.V)^n)
// per channel with their numbers, each light's vectors and factors, where flat and Gouraud
// computed the value, and the arrows N, L, R, V (H) drawn over the image in image pixels, the
// same arrows the viewer draws.

const kArrowColours = {N: '#ffd54a', L: '#ff8a3d', R: '#4fc3f7', H: '#e57cf0', V: '#7ee07e'};

function element(tag, attributes = {}, ...children) {
    const node = document.createElement(tag);
    for (const [name, value] of Object.entries(attributes)) {
        if (value === undefined || value === null) continue;
        if (name === 'class') node.className = value;
        else if (name === 'text') node.textContent = value;
        else node.setAttribute(name, value);
    }
    for (const child of children) if (child !== null && child !== undefined) node.append(child);
    return node;
}

function num(v, digits = 4) {
    if (typeof v !== 'number') return String(v ?? '');
    if (v === 0) return '0';
    return String(Number(v.toPrecision(digits)));
}

function vec(v) {
    if (!Array.isArray(v)) return num(v);
    return `(${v.map((x) => num(x)).join(', ')})`;
}

function arrowColour(name) {
    return kArrowColours[name[0]] || '#ffffff';
}

function specularFactor(ex) {
    return ex.specular_model === 'blinn' ? '(N\u00b7H)^n' : '(R\u00b7V)^n';
}

// The terms as rows of [label, formula, [r,g,b]], in the order the renderer adds them.
function termRows(ex) {
    const rows = [];
    if (ex.emission) rows.push(['emission', 'E', ex.emission]);
    if (ex.ambient) rows.push(['ambient', 'I_a k_a O_d', ex.ambient]);
    for (const light of ex.lights || []) {
        if (light.diffuse) rows.push([`light ${light.index} diffuse`, 'f_att spot I_d k_d O_d (N\u00b7L)', light.diffuse]);
        if (light.specular) rows.push([`light ${light.index} specular`, `f_att spot I_s k_s O_s ${specularFactor(ex)}`, light.specular]);
    }
    return rows;
}

function channelRow(label, formula, rgb, className) {
    const cells = (rgb || []).slice(0, 3).map((v) => element('td', {class: 'n', text: typeof v === 'number' && Number.isInteger(v) && v > 1 ? String(v) : num(v)}));
    return element('tr', {class: className}, element('td', {text: label}), element('td', {class: 'formula', text: formula}), ...cells);
}

const kWhere = {pixel: 'the pixel', centroid: 'the triangle\u2019s centroid (flat)', vertices: 'the vertices (Gouraud), colours interpolated'};

// The explanation as HTML in container (replacing what was there).
export function showExplanation(container, ex) {
    container.textContent = '';
    container.append(element('h2', {text: `Pixel ${ex.x}, ${ex.y}`}));
    const options = [ex.shading, ex.interpolation && `interpolation ${ex.interpolation}`,
                     ex.specular_model && `specular ${ex.specular_model} ${specularFactor(ex)}`,
                     ex.two_sided ? 'two-sided' : null, ex.srgb ? 'sRGB output' : null,
                     ex.ssaa > 1 ? `SSAA ${ex.ssaa}\u00d7${ex.ssaa}` : null].filter(Boolean);
    container.append(element('p', {class: 'note', text: options.join(', ')}));
    if (ex.default_light)
        container.append(element('p', {class: 'note', text: 'The scene has no lights: this is the renderer\u2019s default light.'}));
    if (Array.isArray(ex.samples) && ex.samples.length > 1)
        container.append(element('p', {class: 'note', text: `The pixel is the mean of its ${ex.samples.length} samples ` +
                                                            '(their clamped colours); the terms are the centre sample\u2019s.'}));
    if (!ex.hit) {
        container.append(element('p', {text: 'No surface here: the pixel is the background.'}));
        const table = element('table', {class: 'terms-table'});
        table.append(channelRow('total', 'the background', ex.total, 'total'), channelRow('pixel', '8-bit', ex.pixel, 'pixel'));
        container.append(table);
        return;
    }
    const facts = element('dl', {class: 'facts'});
    const fact = (name, value) => facts.append(element('dt', {text: name}), element('dd', {text: value}));
    fact('object, triangle', `${ex.object}, ${ex.triangle}${ex.back_face ? ' (back face, normal flipped)' : ''}${ex.clipped ? ' (cut by the near plane)' : ''}`);
    fact('evaluated at', kWhere[ex.evaluated_at] || String(ex.evaluated_at));
    fact('position P', vec(ex.position));
    fact('normal N', vec(ex.normal));
    fact('viewer V', vec(ex.view));
    const m = ex.material;
    if (m) fact('material', `k_a ${num(m.ka)}  k_d ${num(m.kd)}  k_s ${num(m.ks)}  n ${num(m.shininess)}  O_d ${vec(m.color)}  O_s ${vec(m.specular_color)}  E ${vec(m.emission)}`);
    container.append(facts);

    // Per channel: each term, the total the renderer computed, and what became of it.
    const table = element('table', {class: 'terms-table'});
    table.append(element('caption', {text: `I = E + I_a k_a O_d + \u03a3 f_att spot (I_d k_d O_d (N\u00b7L) + I_s k_s O_s ${specularFactor(ex)})`}));
    table.append(element('tr', {}, element('th', {text: 'term'}), element('th', {text: ''}),
                         ...['R', 'G', 'B'].map((c) => element('th', {text: c}))));
    for (const [label, formula, rgb] of termRows(ex)) table.append(channelRow(label, formula, rgb));
    table.append(channelRow('total I', 'linear, before clamping', ex.total, 'total'));
    if (ex.clamped) table.append(channelRow('clamped', 'to [0, 1]', ex.clamped));
    if (ex.srgb && ex.encoded) table.append(channelRow('sRGB encoded', '', ex.encoded));
    if (ex.pixel) table.append(channelRow('pixel', '\u00d7 255, rounded', ex.pixel, 'pixel'));
    container.append(table);

    // Flat and Gouraud: where the model was evaluated and how it reached this pixel.
    if (ex.points && ex.points.length && ex.evaluated_at !== 'pixel') {
        const points = element('table', {class: 'points-table'});
        points.append(element('caption', {text: ex.evaluated_at === 'centroid'
            ? 'Flat: the model evaluated once, at the centroid, with the face normal'
            : 'Gouraud: the model evaluated at each vertex, clamped, and the colours interpolated with these weights'}));
        points.append(element('tr', {}, ...['where', 'position', 'normal', 'weight', 'sum', 'colour'].map((h) => element('th', {text: h}))));
        for (const p of ex.points)
            points.append(element('tr', {}, element('td', {text: p.where}), element('td', {text: vec(p.position)}),
                                  element('td', {text: vec(p.normal)}), element('td', {class: 'n', text: num(p.weight)}),
                                  element('td', {text: p.sum ? vec(p.sum) : ''}), element('td', {text: vec(p.colour)})));
        container.append(points);
    }

    for (const light of ex.lights || []) {
        const where = light.position ? ` at ${vec(light.position)}` : light.direction ? ` toward ${vec(light.direction)}` : '';
        const box = element('details', {class: 'light-detail', open: ''});
        box.append(element('summary', {text: `light ${light.index} (${light.type}${where})${light.reached === false ? ': does not reach the point' : ''}`}));
        const dl = element('dl', {class: 'facts'});
        const add = (name, value) => {
            if (value !== undefined && value !== null)
                dl.append(element('dt', {text: name}), element('dd', {text: typeof value === 'string' ? value : vec(value)}));
        };
        add('I_d, I_s', `${vec(light.I_d)}, ${vec(light.I_s)}`);
        if (light.type !== 'directional') add('distance d, f_att', `${num(light.distance)}, ${num(light.f_att)}`);
        if (light.type === 'spot') add('spot', `${num(light.spot)} (cutoff ${num(light.spot_cutoff)}\u00b0, exponent ${num(light.spot_exponent)})`);
        for (const v of ['L', 'R', 'H', 'V', 'N']) add(v, light[v]);
        add('N\u00b7L, R\u00b7V, N\u00b7H', `${num(light.NdotL)}, ${num(light.RdotV)}, ${num(light.NdotH)}`);
        if (m) {
            const dot = ex.specular_model === 'blinn' ? light.NdotH : light.RdotV;
            add('diffuse', `${num(light.f_att)} \u00d7 ${num(light.spot)} \u00d7 ${vec(light.I_d)} \u00d7 ${num(m.kd)} \u00d7 O_d \u00d7 ${num(Math.max(0, light.NdotL))}`);
            add('specular', `${num(light.f_att)} \u00d7 ${num(light.spot)} \u00d7 ${vec(light.I_s)} \u00d7 ${num(m.ks)} \u00d7 ${vec(m.specular_color)} \u00d7 ${num(Math.max(0, dot))}^${num(m.shininess)}`);
        }
        box.append(dl);
        container.append(box);
    }
    const legend = element('p', {class: 'legend'}, 'arrows: ');
    const names = {N: 'normal', L: 'to the light', R: 'reflected L', H: 'half vector', V: 'to the viewer'};
    for (const [name, colour] of Object.entries(kArrowColours)) {
        const swatch = element('span', {class: 'swatch', text: name, title: names[name]});
        swatch.style.color = colour;
        legend.append(swatch, ' ');
    }
    container.append(legend);
}

// The explanation's arrows (image pixels) on the overlay canvas, which covers the image as shown
// at the screen's resolution (imageWidth image pixels across), so that arrows stay thin and
// sharp over a scaled image.
export function drawArrows(overlay, ex, imageWidth = overlay.width) {
    const g = overlay.getContext('2d');
    g.setTransform(1, 0, 0, 1, 0, 0);
    g.clearRect(0, 0, overlay.width, overlay.height);
    if (!ex) return;
    // Image pixel -> overlay pixel; lines and text are in CSS pixels times the device ratio.
    const k = overlay.width / imageWidth;
    const dpr = window.devicePixelRatio || 1;
    g.scale(dpr, dpr);
    const at = (p) => [p[0] * k / dpr, p[1] * k / dpr];
    const marker = (x, y) => {
        g.strokeStyle = 'rgba(0,0,0,0.8)';
        g.lineWidth = 3;
        g.beginPath();
        g.arc(x, y, 4, 0, 2 * Math.PI);
        g.stroke();
        g.strokeStyle = '#fff';
        g.lineWidth = 1.5;
        g.stroke();
    };
    marker(...at([ex.x + 0.5, ex.y + 0.5]));
    for (const arrow of ex.arrows || []) {
        const [x0, y0] = at(arrow.from), [x1, y1] = at(arrow.to);
        const length = Math.hypot(x1 - x0, y1 - y0);
        if (!(length > 0.5)) continue;
        const ux = (x1 - x0) / length, uy = (y1 - y0) / length;
        const head = Math.min(10, length * 0.4);
        const colour = arrowColour(arrow.name);
        const path = () => {
            g.beginPath();
            g.moveTo(x0, y0);
            g.lineTo(x1, y1);
            g.moveTo(x1, y1);
            g.lineTo(x1 - head * (ux - 0.5 * uy), y1 - head * (uy + 0.5 * ux));
            g.moveTo(x1, y1);
            g.lineTo(x1 - head * (ux + 0.5 * uy), y1 - head * (uy - 0.5 * ux));
        };
        g.lineCap = 'round';
        g.strokeStyle = 'rgba(0,0,0,0.75)';
        g.lineWidth = 4;
        path();
        g.stroke();
        g.strokeStyle = colour;
        g.lineWidth = 2;
        path();
        g.stroke();
        g.font = 'bold 12px system-ui, sans-serif';
        g.fillStyle = colour;
        g.strokeStyle = 'rgba(0,0,0,0.8)';
        g.lineWidth = 3;
        const lx = x1 + ux * 8 - 4, ly = y1 + uy * 8 + 4;
        g.strokeText(arrow.name, lx, ly);
        g.fillText(arrow.name, lx, ly);
    }
}
