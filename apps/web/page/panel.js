// The panel: the viewer's panel (apps/viewer/viewer_panel.cpp) in HTML, made at run time from the
// parameter table the module sends (WebSession::parameterTableJson), so that a row added to the
// table appears here as it does in the viewer. Sections and rows follow the viewer's: Shading
// (table "render"), Material ("material" and the top-level ambient), Lights (the [[light]] rows
// of the light's kind), View ("output"), and Camera ("camera", which the viewer drives by its
// orbit only). Each control writes its row's command-line text into the state; one that the
// state does not hold shows the scene's value (read back from the scene file the module writes
// for the state) or the row's default, and a control the state holds has a reset button.
import {formatLight, lightKindUsesKey, lightValue, parseLight, setLightValue} from './state.js';

// Rows the page leaves out though the viewer offers them: the worker count means nothing in
// the single-threaded build, and the threaded build picks it.
const kLeftOut = new Set(['render.threads']);
// The camera rows the page offers (the viewer has its orbit only): where it is, and how it
// projects. near and far are fitted, and the automatic camera's rows lose to eye and target
// once the view has been orbited.
const kCameraRows = ['eye', 'target', 'up', 'fov', 'projection', 'ortho_height', 'up_axis'];

// The viewer's panel gives the field of view a slider of its own (viewer_panel.cpp), as the
// table's camera rows have none.
const kPageSliders = {'camera.fov': {min: 5, max: 120, step: 1, logarithmic: false}};

function pageSlider(row) {
    const slider = kPageSliders[`${row.table}.${row.key}`] || row.slider || {};
    // A float step as the table holds it (0.005 arrives as 0.004999...).
    return {...slider, step: slider.step ? Number(Number(slider.step).toPrecision(6)) : 0};
}

// The row's ParamType as parameter_table.h names it ("whole_number" -> "WholeNumber").
export function typeOf(row) {
    const camel = String(row.type).replace(/_([a-z])/g, (m, c) => c.toUpperCase());
    return camel.charAt(0).toUpperCase() + camel.slice(1);
}

let uniqueId = 0;
function nextId(prefix) {
    return `${prefix}-${++uniqueId}`;
}

function element(tag, attributes = {}, ...children) {
    const node = document.createElement(tag);
    for (const [name, value] of Object.entries(attributes)) {
        if (value === undefined || value === null || value === false) continue;
        if (name === 'class') node.className = value;
        else if (name === 'text') node.textContent = value;
        else if (name.startsWith('on')) node.addEventListener(name.slice(2), value);
        else node.setAttribute(name, value === true ? '' : value);
    }
    for (const child of children) if (child) node.append(child);
    return node;
}

// The name a row goes by: the flag without its dashes, else the key (parameter_table.h
// scriptName), as in the viewer's panel and the URL.
export function rowName(row) {
    return row.flag ? row.flag.replace(/^--/, '') : row.key;
}

function ruleText(rule) {
    if (!rule) return '';
    const min = rule.min, max = rule.max;
    const hasMin = min !== null && min !== undefined && Number.isFinite(Number(min));
    const hasMax = max !== null && max !== undefined && Number.isFinite(Number(max));
    if (hasMin && hasMax) return `${min} to ${max}`;
    if (hasMin) return `${rule.minExclusive || rule.min_exclusive ? '>' : '>='} ${min}`;
    if (hasMax) return `${rule.maxExclusive || rule.max_exclusive ? '<' : '<='} ${max}`;
    return '';
}

function tooltip(row) {
    const parts = [row.help];
    const rule = ruleText(row.rule);
    if (row.hint) parts.push(`${row.flag || row.key} ${row.hint}${rule ? `, ${rule}` : ''}`);
    const shown = row.defaultNote || row.default_note || row.default;
    if (shown !== undefined && shown !== '') parts.push(`default: ${shown}`);
    return parts.filter(Boolean).join('\n');
}

// A number as a person writes it, with no more digits than a slider position means.
function tidy(value, step) {
    if (!Number.isFinite(value)) return '';
    if (step >= 1) return String(Math.round(value));
    return String(Number(value.toPrecision(4)));
}

function splitNumbers(text) {
    return String(text ?? '').split(',').map((s) => s.trim());
}

// "1,0.5,0" or a grey "1" -> "#ff8000" for the colour picker (values over 1 shown as 1).
function colourToHex(text) {
    let parts = splitNumbers(text).map(Number);
    if (parts.length === 1) parts = [parts[0], parts[0], parts[0]];
    return `#${parts.slice(0, 3).map((v) => {
        const byte = Math.round(Math.min(1, Math.max(0, Number.isFinite(v) ? v : 0)) * 255);
        return byte.toString(16).padStart(2, '0');
    }).join('')}`;
}

function hexToColour(hex) {
    const values = [1, 3, 5].map((i) => Number((parseInt(hex.slice(i, i + 2), 16) / 255).toFixed(3)));
    return values[0] === values[1] && values[1] === values[2] ? String(values[0]) : values.join(',');
}

// One control: the widget of a row, made from its type (viewer_panel.cpp parameterWidget).
// set(text) shows a value; onChange(text) is called with the new command-line text.
function makeWidget(row, id, onChange, {positionStep = 0.1} = {}) {
    const widget = makeInputs(row, id, onChange, positionStep);
    // A value that is not a fixed default ("framed", "fitted") shows as that note when not given.
    const note = row.defaultNote || row.default_note;
    if (widget && note)
        for (const input of widget.node.querySelectorAll ? [widget.node, ...widget.node.querySelectorAll('input')] : [])
            if (input.tagName === 'INPUT' && input.type !== 'range' && input.type !== 'color') input.placeholder = note;
    return widget;
}

function makeInputs(row, id, onChange, positionStep) {
    const slider = pageSlider(row);
    const hasSlider = slider.max > slider.min;
    switch (typeOf(row)) {
        case 'Choice': {
            const select = element('select', {id, onchange: () => onChange(select.value)});
            for (const choice of row.choices || []) select.append(element('option', {value: choice, text: choice}));
            return {node: select, set: (text) => { select.value = text; }};
        }
        case 'OnOff': {
            const box = element('input', {type: 'checkbox', id, onchange: () => onChange(box.checked ? 'on' : 'off')});
            return {node: box, set: (text) => { box.checked = text === 'on' || text === 'true'; }};
        }
        case 'Number':
        case 'WholeNumber': {
            const whole = typeOf(row) === 'WholeNumber';
            const step = slider.step > 0 ? slider.step : whole ? 1 : 0;
            const number = element('input', {type: 'number', id, class: 'number', step: step || 'any',
                                             inputmode: 'decimal'});
            const rule = row.rule || {};
            if (Number.isFinite(Number(rule.min)) && rule.min !== null) number.min = rule.min;
            if (Number.isFinite(Number(rule.max)) && rule.max !== null) number.max = rule.max;
            number.addEventListener('change', () => { if (number.value !== '') onChange(number.value); });
            if (!hasSlider) return {node: number, set: (text) => { number.value = text; }};
            // A logarithmic slider moves through log(value) (shininess 1 to 512).
            const log = slider.logarithmic && slider.min > 0;
            const toRange = (v) => (log ? Math.log(v) : v);
            const fromRange = (r) => (log ? Math.exp(r) : r);
            const range = element('input', {type: 'range', class: 'range', 'aria-label': rowName(row),
                                            min: toRange(slider.min), max: toRange(slider.max),
                                            step: log || !step ? 'any' : step});
            range.addEventListener('input', () => {
                const text = tidy(fromRange(Number(range.value)), whole ? 1 : step);
                number.value = text;
                onChange(text);
            });
            const set = (text) => {
                number.value = text;
                const v = Number(text);
                if (Number.isFinite(v) && (!log || v > 0)) range.value = toRange(v);
            };
            return {node: element('span', {class: 'slider'}, range, number), set};
        }
        case 'Colour':
        case 'ColourAlpha': {
            // The text is the value (components may exceed 1, which a picker cannot show); the
            // picker sets the first three.
            const text = element('input', {type: 'text', id, class: 'text colour-text', spellcheck: 'false',
                                           autocomplete: 'off'});
            const picker = element('input', {type: 'color', class: 'picker', 'aria-label': `${rowName(row)} colour`});
            text.addEventListener('change', () => onChange(text.value.trim()));
            picker.addEventListener('input', () => {
                let value = hexToColour(picker.value);
                const alpha = splitNumbers(text.value)[3];
                if (typeOf(row) === 'ColourAlpha' && alpha !== undefined) {
                    const rgb = value.includes(',') ? value : `${value},${value},${value}`;
                    value = `${rgb},${alpha}`;
                }
                text.value = value;
                onChange(value);
            });
            return {node: element('span', {class: 'colour'}, picker, text),
                    set: (value) => { text.value = value; picker.value = colourToHex(value); }};
        }
        case 'Vector':
        case 'Direction':
        case 'Attenuation': {
            const step = slider.step > 0 ? slider.step : row.key === 'position' ? positionStep : 0.01;
            const names = typeOf(row) === 'Attenuation' ? ['A', 'B', 'C'] : ['X', 'Y', 'Z'];
            const inputs = names.map((name, i) => element('input', {
                type: 'number', class: 'number', step, inputmode: 'decimal',
                id: i === 0 ? id : undefined, 'aria-label': `${rowName(row)} ${name}`, title: name}));
            const changed = () => {
                if (inputs.some((input) => input.value === '')) return;
                onChange(inputs.map((input) => input.value).join(','));
            };
            for (const input of inputs) input.addEventListener('change', changed);
            return {node: element('span', {class: 'vector'}, ...inputs),
                    set: (text) => {
                        const parts = splitNumbers(text);
                        inputs.forEach((input, i) => { input.value = parts[i] ?? ''; });
                    }};
        }
        case 'Terms': {
            // The four terms as check boxes (kTermNames); the list is their names.
            const terms = ['ambient', 'diffuse', 'specular', 'emission'];
            const boxes = terms.map((term) => element('input', {type: 'checkbox', 'aria-label': term}));
            const changed = () => onChange(terms.filter((_, i) => boxes[i].checked).join(','));
            for (const box of boxes) box.addEventListener('change', changed);
            const node = element('span', {class: 'terms', id, role: 'group'},
                                 ...terms.map((term, i) => element('label', {}, boxes[i], term)));
            return {node, set: (text) => {
                const on = String(text ?? '').split(',');
                boxes.forEach((box, i) => { box.checked = on.includes(terms[i]); });
            }};
        }
        case 'Size': {
            const input = element('input', {type: 'text', id, class: 'text size-text', spellcheck: 'false',
                                            pattern: '\\d+x\\d+', autocomplete: 'off'});
            input.addEventListener('change', () => onChange(input.value.trim()));
            return {node: input, set: (text) => { input.value = text; }};
        }
        default:
            return null;
    }
}

// The resolved scene from the scene file the module writes for a state (scene_writer.cpp's
// format: tables, [[light]] and [[object]] arrays, values on one line but an object's matrix),
// as command-line text per key: {'': {ambient}, output: {...}, render, camera, lights: [{...}],
// material: {...} (the first object's)}.
export function readSceneText(text) {
    const scene = {'': {}, output: {}, render: {}, camera: {}, lights: [], material: {}};
    let table = scene[''];
    let objects = 0;
    for (const rawLine of text.split('\n')) {
        const line = rawLine.trim();
        if (line === '' || line.startsWith('#')) continue;
        if (line === '[[light]]') {
            table = {};
            scene.lights.push(table);
        } else if (line === '[[object]]') {
            ++objects;
            table = {};
        } else if (line === '[object.material]') {
            table = objects === 1 ? scene.material : {};
        } else if (/^\[[a-z_]+\]$/.test(line)) {
            table = scene[line.slice(1, -1)] || {};
        } else {
            const match = line.match(/^([a-z_]+)\s*=\s*(.*)$/);
            if (match) table[match[1]] = tomlToText(match[1], match[2]);
        }
    }
    return scene;
}

function tomlToText(key, value) {
    if (value.startsWith('"')) return JSON.parse(value);
    if (value === 'true') return 'on';
    if (value === 'false') return 'off';
    if (value.startsWith('[')) {
        const items = value.slice(1, -1).split(',').map((s) => s.trim()).filter(Boolean)
            .map((s) => (s.startsWith('"') ? JSON.parse(s) : s));
        return key === 'size' ? items.join('x') : items.join(',');
    }
    return value;
}

export class Panel {
    // app: {state (a State), change(edit, source), table rows, requestEye() -> Promise of
    // {eye, target}}; see main.js.
    constructor(root, app, table, {threaded = false} = {}) {
        this.root = root;
        this.app = app;
        this.table = table;
        this.threaded = threaded;
        this.controls = new Map();  // source -> {widget, row, reset, error, holder}
        this.resolved = null;       // readSceneText of the state's scene file
        this.lightsBox = null;
        this.build();
    }

    rows(table, owner) {
        return this.table.filter((row) => row.table === table && (owner === undefined || row.owner === owner)
            && !row.shorthand && typeOf(row) !== 'Light' && typeOf(row) !== 'Path' && !kLeftOut.has(`${table}.${row.key}`)
            && (row.viewer || table === 'camera'));
    }

    section(title, open = true) {
        const body = element('div', {class: 'section-body'});
        const details = element('details', {class: 'section', open}, element('summary', {text: title}), body);
        this.root.append(details);
        return body;
    }

    build() {
        this.root.textContent = '';
        this.globalError = element('p', {class: 'error global-error', role: 'alert', hidden: true});
        this.root.append(this.globalError);
        const shading = this.section('Shading');
        for (const row of this.rows('render')) this.addRow(shading, row);
        shading.append(this.aloneButtons());
        const material = this.section('Material');
        material.append(element('p', {class: 'note', text: 'applies to every object; shown: the first object\u2019s'}));
        for (const row of this.rows('material')) this.addRow(material, row);
        for (const row of this.rows('', 'scene')) this.addRow(material, row);
        this.lightsBox = this.section('Lights');
        const view = this.section('View');
        for (const row of this.rows('output')) this.addRow(view, row);
        const camera = this.section('Camera', false);
        for (const key of kCameraRows) {
            const row = this.table.find((r) => r.table === 'camera' && r.key === key);
            if (row) this.addRow(camera, row);
        }
        camera.append(element('p', {class: 'note', text: 'Drag the image to orbit, shift-drag to pan, wheel or pinch to zoom.'}),
                      element('button', {type: 'button', text: 'Reset camera', onclick: () => this.app.change((s) => {
                          for (const row of this.table) if (row.table === 'camera' && row.flag) s.remove(rowName(row));
                      }, 'camera')}));
        this.refresh();
    }

    // "alone:" ambient / diffuse / specular / all, as in the viewer: the terms that reach the
    // image, emission kept as it is.
    aloneButtons() {
        const box = element('div', {class: 'row alone'}, element('span', {class: 'label', text: 'alone'}));
        const terms = this.controls.get('terms');
        for (const name of ['ambient', 'diffuse', 'specular', 'all']) {
            box.append(element('button', {type: 'button', class: 'small', text: name, onclick: () => {
                const current = (this.currentText('terms', terms && terms.row) || '').split(',');
                const list = (name === 'all' ? ['ambient', 'diffuse', 'specular'] : [name])
                    .concat(current.includes('emission') ? ['emission'] : []);
                this.app.change((s) => s.set('terms', list.join(',')), 'terms');
            }}));
        }
        return box;
    }

    addRow(parent, row) {
        const name = rowName(row);
        const id = nextId(`p-${name}`);
        const widget = makeWidget(row, id, (text) => this.app.change((s) => s.set(name, text), name));
        if (!widget) return;
        const reset = element('button', {type: 'button', class: 'reset', title: `reset ${name} to the scene's value`,
                                         'aria-label': `reset ${name}`, text: '\u21ba',
                                         onclick: () => this.app.change((s) => s.remove(name), name)});
        const error = element('div', {class: 'error', role: 'alert', hidden: true});
        const holder = element('div', {class: 'row', title: tooltip(row)},
                               element('label', {class: 'label', for: id, text: name}), widget.node, reset, error);
        parent.append(holder);
        this.controls.set(name, {widget, row, reset, error, holder});
    }

    // The value of name as the panel shows it: the state's, else the scene's, else the row's
    // default.
    currentText(name, row) {
        const given = this.app.state.get(name);
        if (given !== undefined) return given;
        if (row && this.resolved) {
            const resolvedTable = row.table === 'material' ? this.resolved.material : this.resolved[row.table];
            if (resolvedTable && resolvedTable[row.key] !== undefined) return resolvedTable[row.key];
        }
        // "framed", "fitted": the renderer's choice, shown as the note (a placeholder).
        if (row && (row.defaultNote || row.default_note)) return '';
        return row ? row.default ?? '' : '';
    }

    setResolved(sceneText) {
        this.resolved = sceneText ? readSceneText(sceneText) : null;
        this.refresh();
    }

    refresh() {
        for (const [name, control] of this.controls) {
            const active = document.activeElement;
            // The widget being typed in keeps what is typed.
            if (!(active && control.holder.contains(active) && active.type !== 'range' && active.type !== 'checkbox'))
                control.widget.set(this.currentText(name, control.row));
            const given = this.app.state.has(name);
            control.reset.hidden = !given;
            control.holder.classList.toggle('given', given);
        }
        this.buildLights();
    }

    // The lights the panel edits: the state's --light texts, else the scene's own lights (shown
    // so that they can be edited: the first edit writes them all into the state, as the first
    // --light replaces the scene's lights).
    lightItems() {
        const given = this.app.state.lights();
        if (given.length) return {items: given.map(parseLight), fromScene: false};
        const scene = this.resolved ? this.resolved.lights : [];
        return {items: scene.map((light) => Object.entries(light)), fromScene: true};
    }

    editLights(edit, source) {
        const {items} = this.lightItems();
        const copy = items.map((light) => light.map(([k, v]) => [k, v]));
        edit(copy);
        this.app.change((s) => s.setLights(copy.map(formatLight)), source);
    }

    // A new light where the camera is (a point light is a headlight until moved), shining at
    // the target.
    async addLight(kind) {
        const {eye, target} = await this.app.requestEye();
        const round = (v) => (Math.abs(v) < 1e-4 ? 0 : Number(v.toPrecision(4)));
        const e = eye ? splitNumbers(eye).map(Number) : [0, 0, 3];
        const t = target ? splitNumbers(target).map(Number) : [0, 0, 0];
        const light = [['type', kind]];
        if (kind !== 'directional') light.push(['position', e.map(round).join(',')]);
        if (kind !== 'point') light.push(['direction', t.map((v, i) => round(v - e[i])).join(',')]);
        if (kind === 'spot') light.push(['cutoff', '25']);
        this.editLights((lights) => lights.push(light), 'light');
    }

    // The lights' widgets are made again only when the lights' number or kinds change, so that
    // a slider being dragged is not taken from under the pointer.
    buildLights() {
        const box = this.lightsBox;
        if (!box) return;
        const {items, fromScene} = this.lightItems();
        const shape = JSON.stringify([fromScene, items.map((light) => lightValue(light, 'type') || 'point')]);
        if (shape !== this.lightShape) {
            this.lightShape = shape;
            this.makeLightWidgets(items, fromScene);
        }
        const active = document.activeElement;
        for (const {widget, index, key, reset, holder, required} of this.lightWidgets) {
            const value = lightValue(items[index], key);
            const typing = active && holder.contains(active) && active.type !== 'range' && active.type !== 'checkbox';
            if (!typing) widget.set(value ?? (key === 'type' ? 'point' : widget.fallback));
            // The scene's lights hold every key: nothing to reset until they are the state's.
            reset.hidden = value === undefined || required || fromScene;
        }
    }

    makeLightWidgets(items, fromScene) {
        const box = this.lightsBox;
        box.textContent = '';
        this.lightWidgets = [];
        this.lightErrors = new Map();
        const add = element('div', {class: 'row add-light'});
        for (const kind of ['point', 'directional', 'spot'])
            add.append(element('button', {type: 'button', class: 'small', text: `+ ${kind}`,
                                          onclick: () => this.addLight(kind)}));
        box.append(add);
        this.lightError = element('div', {class: 'error', role: 'alert', hidden: true});
        box.append(this.lightError);
        if (!items.length) {
            box.append(element('p', {class: 'note', text: 'none: the renderer adds one near the camera'}));
            return;
        }
        if (fromScene)
            box.append(element('p', {class: 'note', text: 'the scene\u2019s lights; an edit writes them into the link'}));
        const lightRows = this.table.filter((row) => row.table === 'light' && !row.shorthand);
        items.forEach((light, index) => {
            const kind = lightValue(light, 'type') || 'point';
            const group = element('fieldset', {class: 'light'},
                                  element('legend', {text: `light ${index} (${kind})`}));
            for (const row of lightRows) {
                if (!lightKindUsesKey(kind, row.key)) continue;
                const id = `light-${index}-${row.key}`;
                const source = `light:${index}:${row.key}`;
                const widget = makeWidget(row, id, (text) => this.editLights((lights) => {
                    if (row.key === 'type') retype(lights[index], text);
                    else setLightValue(lights[index], row.key, text);
                }, source));
                if (!widget) continue;
                widget.fallback = row.default ?? '';
                const required = row.key === 'type' || (row.defaultNote || row.default_note) === 'required';
                const reset = element('button', {type: 'button', class: 'reset', text: '\u21ba', 'aria-label': `reset light ${index} ${row.key}`,
                                                 title: `reset ${row.key} to its default`, hidden: true,
                                                 onclick: () => this.editLights((lights) => setLightValue(lights[index], row.key, undefined), source)});
                const error = element('div', {class: 'error', role: 'alert', hidden: true});
                const holder = element('div', {class: 'row', title: tooltip(row)},
                                       element('label', {class: 'label', for: id, text: row.key}), widget.node, reset, error);
                group.append(holder);
                this.lightErrors.set(source, error);
                this.lightWidgets.push({widget, index, key: row.key, reset, holder, required});
            }
            group.append(element('button', {type: 'button', class: 'small', text: 'remove',
                                            'aria-label': `remove light ${index}`,
                                            onclick: () => this.editLights((lights) => lights.splice(index, 1), 'light')}));
            box.append(group);
        });
    }

    // An error from the module for the state that source's edit made: shown at that control,
    // or at the control the message names ("--ks: ..."), or above the panel.
    showError(source, message) {
        this.clearErrors();
        const flag = (message.match(/^--([a-z-]+)/) || [])[1];
        let target = null;
        if (source && source.startsWith('light') && (!flag || flag === 'light'))
            target = (this.lightErrors && this.lightErrors.get(source)) || this.lightError;
        else if (source && this.controls.has(source) && (!flag || flag === source))
            target = this.controls.get(source).error;
        else if (flag === 'light')
            target = this.lightError;
        else if (flag && this.controls.has(flag))
            target = this.controls.get(flag).error;
        target = target || this.globalError;
        target.textContent = message;
        target.hidden = false;
        const details = target.closest('details');
        if (details) details.open = true;
    }

    clearErrors() {
        for (const node of this.root.querySelectorAll('.error')) {
            node.hidden = true;
            node.textContent = '';
        }
    }
}

// A light given a new kind keeps the keys that kind uses and gains those it needs.
function retype(light, kind) {
    const position = lightValue(light, 'position');
    const direction = lightValue(light, 'direction');
    for (const [key] of [...light]) if (!lightKindUsesKey(kind, key)) setLightValue(light, key, undefined);
    setLightValue(light, 'type', kind);
    if (kind !== 'directional' && position === undefined) setLightValue(light, 'position', '0,0,3');
    if (kind !== 'point' && direction === undefined)
        setLightValue(light, 'direction', position ? position.split(',').map((v) => tidy(-Number(v), 0.001)).join(',') : '0,0,-1');
}
