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

// The terms as rows of [label, formula, [r,g,b]].
function termRows(ex) {
    const rows = [];
    if (ex.ambient) rows.push(['ambient', 'I_a k_a O', ex.ambient]);
    if (ex.emission) rows.push(['emission', 'E', ex.emission]);
    for (const light of ex.lights || []) {
        const i = light.index ?? rows.length;
        const spec = ex.specular_model === 'blinn' || light.RdotV === undefined ? '(N\u00b7H)^n' : '(R\u00b7V)^n';
        if (light.diffuse) rows.push([`light ${i} diffuse`, 'f_att I_d k_d O (N\u00b7L)', light.diffuse]);
        if (light.specular) rows.push([`light ${i} specular`, `f_att I_s k_s O_s ${spec}`, light.specular]);
    }
    return rows;
}

// The explanation as HTML in container (replacing what was there).
export function showExplanation(container, ex) {
    container.textContent = '';
    const title = element('h2', {text: `Pixel ${ex.x}, ${ex.y}`});
    container.append(title);
    if (!ex.hit) {
        container.append(element('p', {text: 'No surface here: the pixel is the background.'}));
        if (ex.pixel) container.append(element('p', {text: `pixel ${vec(ex.pixel)}`}));
        return;
    }
    const facts = element('dl', {class: 'facts'});
    const fact = (name, value) => facts.append(element('dt', {text: name}), element('dd', {text: value}));
    fact('object, triangle', `${ex.object}, ${ex.triangle}`);
    fact('shading', `${ex.shading}, evaluated at the ${ex.evaluated_at}`);
    fact('position', vec(ex.position));
    fact('normal N', vec(ex.normal));
    fact('view V', vec(ex.view));
    container.append(facts);
    if (Array.isArray(ex.samples) && ex.samples.length > 1)
        container.append(element('p', {class: 'note', text: `SSAA: the pixel is the mean of ${ex.samples.length} samples; ` +
                                                            'the terms below are the centre sample\u2019s.'}));
    if (ex.default_light || ex.defaultLight)
        container.append(element('p', {class: 'note', text: 'The scene has no lights: this is the renderer\u2019s default light.'}));

    // Per channel: each term's value, their sum, and the total the renderer computed.
    const rows = termRows(ex);
    const table = element('table', {class: 'terms-table'});
    table.append(element('caption', {text: 'I = I_a k_a O + \u03a3 f_att (I_d k_d O (N\u00b7L) + I_s k_s O_s (R\u00b7V)^n)'}));
    table.append(element('tr', {}, element('th', {text: 'term'}), element('th', {text: ''}),
                         ...['R', 'G', 'B'].map((c) => element('th', {text: c}))));
    const sum = [0, 0, 0];
    for (const [label, formula, rgb] of rows) {
        rgb.slice(0, 3).forEach((v, c) => { sum[c] += v; });
        table.append(element('tr', {}, element('td', {text: label}), element('td', {class: 'formula', text: formula}),
                             ...rgb.slice(0, 3).map((v) => element('td', {class: 'n', text: num(v)}))));
    }
    if (ex.total) {
        const adds = ex.total.slice(0, 3).every((t, c) => Math.abs(t - sum[c]) <= 1e-4 * Math.max(1, Math.abs(t)));
        table.append(element('tr', {class: 'total'}, element('td', {text: 'total I'}),
                             element('td', {class: 'formula', text: adds ? '= the sum, before clamping' : 'linear, before clamping'}),
                             ...ex.total.slice(0, 3).map((v) => element('td', {class: 'n', text: num(v)}))));
    }
    if (ex.pixel)
        table.append(element('tr', {class: 'pixel'}, element('td', {text: 'pixel'}),
                             element('td', {class: 'formula', text: 'clamped, encoded, 8-bit'}),
                             ...ex.pixel.slice(0, 3).map((v) => element('td', {class: 'n', text: String(v)}))));
    container.append(table);

    // Flat and Gouraud: where the model was evaluated and how it reached this pixel.
    if (ex.points && ex.points.length && ex.evaluated_at !== 'pixel') {
        const points = element('table', {class: 'points-table'});
        points.append(element('caption', {text: ex.evaluated_at === 'centroid'
            ? 'Flat: the model evaluated once, at the triangle\u2019s centroid'
            : 'Gouraud: the model evaluated at the vertices, the colours interpolated'}));
        points.append(element('tr', {}, ...['where', 'position', 'normal', 'weight', 'colour'].map((h) => element('th', {text: h}))));
        for (const p of ex.points)
            points.append(element('tr', {}, element('td', {text: p.where}), element('td', {text: vec(p.position)}),
                                  element('td', {text: vec(p.normal)}), element('td', {class: 'n', text: num(p.weight)}),
                                  element('td', {text: vec(p.colour)})));
        container.append(points);
    }

    for (const light of ex.lights || []) {
        const box = element('details', {class: 'light-detail', open: ''});
        box.append(element('summary', {text: `light ${light.index} (${light.type})`}));
        const dl = element('dl', {class: 'facts'});
        const add = (name, value) => {
            if (value !== undefined) dl.append(element('dt', {text: name}), element('dd', {text: typeof value === 'string' ? value : vec(value)}));
        };
        add('position', light.position);
        add('direction', light.direction);
        add('distance d', light.distance);
        add('f_att', light.f_att);
        add('spot', light.spot);
        for (const v of ['L', 'R', 'H', 'V', 'N']) add(v, light[v]);
        add('N\u00b7L', light.NdotL);
        add('R\u00b7V', light.RdotV);
        add('N\u00b7H', light.NdotH);
        box.append(dl);
        container.append(box);
    }
    const legend = element('p', {class: 'legend'});
    for (const [name, colour] of Object.entries(kArrowColours)) {
        const swatch = element('span', {class: 'swatch', text: name});
        swatch.style.color = colour;
        legend.append(swatch, ' ');
    }
    container.append(legend);
}

// The explanation's arrows (image pixels) on the overlay canvas, which has the image's size.
export function drawArrows(overlay, ex) {
    const g = overlay.getContext('2d');
    g.clearRect(0, 0, overlay.width, overlay.height);
    if (!ex) return;
    const marker = (x, y) => {
        g.strokeStyle = 'rgba(0,0,0,0.8)';
        g.lineWidth = 3;
        g.beginPath();
        g.arc(x + 0.5, y + 0.5, 4, 0, 2 * Math.PI);
        g.stroke();
        g.strokeStyle = '#fff';
        g.lineWidth = 1.5;
        g.stroke();
    };
    marker(ex.x, ex.y);
    for (const arrow of ex.arrows || []) {
        const [x0, y0] = arrow.from, [x1, y1] = arrow.to;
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
