// The lecture's figures, live (docs/web/lecture.md): each figure of the PNG gallery opens in the
// page with its scene, its title and caption, and a slider for each swept parameter. The data is
// figures.json, written at build time by `shadelab gallery --list-json` from the same sweep
// files (scenes/gallery/*.sheet.toml) and the same C++ reader as the PNGs, so a slider at a
// panel's position renders exactly that panel. Where a parameter is a number, the slider is free
// between the panels' values (logarithmic where the parameter table says so, e.g. shininess) and
// snaps to a panel's value when close to it.
//
// mount(container, page) is called by main.js (page: its `page` object).

const kSteps = 1000;  // positions of a free slider
const kSnap = 8;      // a free slider this close to a panel's value (in positions) takes it

function element(tag, attributes = {}, ...children) {
    const node = document.createElement(tag);
    for (const [key, value] of Object.entries(attributes)) {
        if (key === 'text') node.textContent = value;
        else if (key === 'className') node.className = value;
        else node.setAttribute(key, value);
    }
    for (const child of children) if (child) node.append(child);
    return node;
}

// A number as the slider shows and sets it: four significant digits, no trailing zeros.
function numberText(x) {
    return String(Number(x.toPrecision(4)));
}

// A free axis: slider position <-> value (linear or logarithmic between min and max).
function freeScale(continuous) {
    const {min, max} = continuous;
    const log = continuous.logarithmic && min > 0;
    const toValue = (p) => (log ? min * Math.pow(max / min, p / kSteps) : min + ((max - min) * p) / kSteps);
    const toPosition = (v) => (log ? (kSteps * Math.log(v / min)) / Math.log(max / min)
                                   : (kSteps * (v - min)) / (max - min));
    return {toValue, toPosition};
}

// The view's own few rules (the page's style.css is the page's), added once.
function addStyle() {
    if (document.getElementById('gallery-style')) return;
    const style = element('style', {id: 'gallery-style'});
    style.textContent = `
.figure-axes .figure-axis { display: flex; gap: 8px; align-items: center; }
.figure-axes .figure-axis input { flex: 1; }
.figure-list { list-style: none; padding-left: 0; }
.figure-list li { margin: 4px 0; }
.figure-open { text-align: left; }
.figure-open[aria-pressed=true] { font-weight: bold; }`;
    document.head.append(style);
}

class LiveFigure {
    constructor(figure, page, box) {
        this.figure = figure;
        this.page = page;
        this.box = box;
        // Per axis: the panel value index, and for a free axis the value the slider set (null
        // when it sits on a panel's value).
        this.at = figure.axes.map(() => 0);
        this.free = figure.axes.map(() => null);
    }

    // The panel at the current indices, and its fragment with the free values put in.
    fragment() {
        const panel = this.figure.panels.find((p) => p.at.every((v, i) => v === this.at[i])) ||
                      this.figure.panels[0];
        const state = this.page.State.fromFragment(panel.fragment);
        this.figure.axes.forEach((axis, i) => {
            if (this.free[i] !== null) state.set(axis.continuous.option, this.free[i]);
        });
        return state.toFragment();
    }

    show() {
        const figure = this.figure;
        let caption = figure.caption;
        if (figure.special)
            caption += ` The PNG gallery also shows ${figure.special}: open the printed figure below.`;
        this.page.showFigure({fragment: this.fragment(), title: figure.title, caption});
        this.controls = element('div', {className: 'figure-axes', id: 'figure-axes'});
        figure.axes.forEach((axis, i) => {
            if (axis.values.length > 1) this.controls.append(this.axisControl(axis, i));
        });
        const links = element('p', {className: 'figure-links'},
            element('a', {href: `gallery/${figure.name}.png`, target: '_blank', rel: 'noopener',
                          text: 'the printed figure (PNG)'}),
            ' · ',
            element('a', {href: 'gallery/index.html', target: '_blank', rel: 'noopener',
                          text: 'all figures'}));
        this.controls.append(links);
        const old = this.box.querySelector('#figure-axes');
        if (old) old.replaceWith(this.controls);
        else this.box.append(this.controls);
    }

    apply() {
        this.page.setState(this.fragment());
    }

    axisControl(axis, i) {
        const id = `figure-axis-${i}`;
        const row = element('div', {className: 'row figure-axis'});
        const label = element('label', {for: id, text: axis.name});
        const input = element('input', {type: 'range', id});
        const output = element('output', {for: id});
        row.append(label, input, output);
        const values = axis.values;
        const show = () => {
            output.textContent = this.free[i] ?? values[this.at[i]].label;
        };
        if (axis.continuous) {
            const scale = freeScale(axis.continuous);
            const ticks = element('datalist', {id: `${id}-ticks`});
            const positions = values.map((v) => scale.toPosition(Number(v.text)));
            for (const p of positions) ticks.append(element('option', {value: String(Math.round(p))}));
            row.append(ticks);
            input.setAttribute('list', ticks.id);
            input.min = 0;
            input.max = kSteps;
            input.step = 1;
            input.value = Math.round(positions[this.at[i]]);
            input.addEventListener('input', () => {
                const p = Number(input.value);
                let nearest = 0;
                positions.forEach((q, k) => {
                    if (Math.abs(q - p) < Math.abs(positions[nearest] - p)) nearest = k;
                });
                this.at[i] = nearest;
                this.free[i] = Math.abs(positions[nearest] - p) <= kSnap ? null : numberText(scale.toValue(p));
                show();
                this.apply();
            });
        } else {
            input.min = 0;
            input.max = values.length - 1;
            input.step = 1;
            input.value = this.at[i];
            input.addEventListener('input', () => {
                this.at[i] = Number(input.value);
                show();
                this.apply();
            });
        }
        show();
        return row;
    }
}

export async function mount(container, page) {
    const response = await fetch(new URL('figures.json', document.baseURI));
    if (!response.ok) throw new Error(`figures.json: ${response.status}`);
    const {figures} = await response.json();
    const box = document.getElementById('figure-box');
    addStyle();
    container.append(element('h2', {text: 'Lecture figures'}),
                     element('p', {className: 'hint',
                                   text: 'Each figure of the lecture with its scene: move a slider to step through ' +
                                         'the figure\'s panels, or between them where the parameter is a number.'}));
    const list = element('ul', {className: 'figure-list'});
    let current = null;
    for (const figure of figures) {
        const button = element('button', {type: 'button', className: 'figure-open',
                                           'data-figure': figure.name, text: figure.title});
        button.addEventListener('click', () => {
            for (const b of list.querySelectorAll('button')) b.setAttribute('aria-pressed', 'false');
            button.setAttribute('aria-pressed', 'true');
            current = new LiveFigure(figure, page, box);
            current.show();
        });
        list.append(element('li', {}, button));
    }
    container.append(list);
    // For the browser test: the figures and opening one by name.
    window.shadelabFigures = {
        figures,
        open(name) {
            const button = list.querySelector(`[data-figure="${name}"]`);
            if (!button) throw new Error(`no figure ${name}`);
            button.click();
            return current;
        },
    };
}
