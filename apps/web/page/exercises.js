// Exercises, "match this image" (docs/web/lecture.md): the target, rendered from the exercise's
// hidden parameters, beside the student's render, with the difference image and the score kept
// live as the controls move; "reveal" shows the hidden values and the explanation. The exercise
// files (files/exercises/*.exercise.toml) are read by the C++ reader of the viewer and the tests
// (scene/exercise_file.h) and scored by its C++ score (image/image_score.h), both through
// lecture_worker.js. The student changes the exercise's parameters here, or everything in the
// Explore panel: the target, the difference and the score stay under the image until the
// exercise is closed.
//
// mount(container, page) is called by main.js (page: its `page` object).
import {parseLight, formatLight} from './state.js';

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

// The view's own few rules (the page's style.css is the page's), added once.
function addStyle() {
    if (document.getElementById('exercises-style')) return;
    const style = element('style', {id: 'exercises-style'});
    style.textContent = `
.exercise-images { display: flex; gap: 12px; flex-wrap: wrap; align-items: flex-start; }
.exercise-images figure { margin: 0; }
.exercise-images canvas { max-width: 100%; border: 1px solid rgba(128, 128, 128, 0.4); }
.exercise-score.is-solved { color: #1a7f37; font-weight: bold; }
.exercise-control { display: flex; flex-wrap: wrap; gap: 6px; align-items: center; }
.light-items { display: grid; grid-template-columns: auto 1fr; gap: 4px 8px; width: 100%; }
.exercise-list { list-style: none; padding-left: 0; }
.exercise-list li { margin: 4px 0; }
.exercise-hidden { padding-left: 1.5em; }`;
    document.head.append(style);
}

// Requests to lecture_worker.js, each answered by its id.
class LectureWorker {
    constructor() {
        this.worker = new Worker(new URL('lecture_worker.js', import.meta.url));
        this.pending = new Map();
        this.next = 1;
        this.worker.onmessage = ({data}) => {
            const waiter = this.pending.get(data.id);
            if (!waiter) return;
            this.pending.delete(data.id);
            if (data.type === 'error') waiter.reject(new Error(data.message));
            else waiter.resolve(data);
        };
    }
    request(message, transfer = []) {
        const id = this.next++;
        return new Promise((resolve, reject) => {
            this.pending.set(id, {resolve, reject});
            this.worker.postMessage({...message, id}, transfer);
        });
    }
}

function drawPixels(canvas, width, height, pixels) {
    canvas.width = width;
    canvas.height = height;
    canvas.getContext('2d').putImageData(new ImageData(new Uint8ClampedArray(pixels), width, height), 0, 0);
}

// The row of the parameter table a state name stands for ("shininess" -> --shininess).
function rowOf(table, name) {
    return (table || []).find((row) => row.flag === `--${name}`);
}

// A control for one name of `vary`, bound to the page's state.
function varyControl(name, page) {
    const row = rowOf(page.table, name);
    const wrap = element('div', {className: 'row exercise-control'});
    const id = `exercise-${name}`;
    wrap.append(element('label', {for: id, text: name, title: row ? row.help : ''}));
    const current = () => page.state().get(name);
    const set = (text) => page.change((s) => s.set(name, text), name);

    if (name === 'light') {
        // Each item of the (first) light's text: "position=-1,1,2 attenuation=1,0,0".
        const items = parseLight(page.state().lights()[0] || '');
        const fields = element('div', {className: 'light-items'});
        for (const [key, value] of items) {
            const input = element('input', {type: 'text', className: 'text', id: `${id}-${key}`, spellcheck: 'false'});
            input.value = value;
            input.addEventListener('change', () => {
                const now = parseLight(page.state().lights()[0] || '').map(([k, v]) => [k, k === key ? input.value.trim() : v]);
                page.change((s) => s.setLights([formatLight(now), ...s.lights().slice(1)]), 'light');
            });
            fields.append(element('label', {for: input.id, text: key}), input);
        }
        wrap.append(fields);
        return wrap;
    }
    if (row && row.type === 'choice') {
        const select = element('select', {id});
        for (const choice of row.choices) select.append(element('option', {value: choice, text: choice}));
        select.value = current() ?? row.default;
        select.addEventListener('change', () => set(select.value));
        wrap.append(select);
        return wrap;
    }
    if (row && row.type === 'terms') {
        const on = new Set((current() ?? row.default).split(','));
        const names = ['ambient', 'diffuse', 'specular', 'emission'];
        for (const term of names) {
            const box = element('input', {type: 'checkbox', id: `${id}-${term}`});
            box.checked = on.has(term);
            box.addEventListener('change', () => {
                const chosen = names.filter((t) => document.getElementById(`${id}-${t}`).checked);
                set(chosen.join(','));
            });
            wrap.append(box, element('label', {for: box.id, text: term}));
        }
        return wrap;
    }
    // A number: a slider for the table's range and a field for the exact value.
    const number = element('input', {type: 'number', id, step: 'any'});
    number.value = current() ?? (row ? row.default : '');
    const slider = element('input', {type: 'range', 'aria-label': `${name} slider`});
    const s = row ? row.slider : {min: 0, max: 1, logarithmic: false};
    const log = s.logarithmic && s.min > 0;
    const toValue = (p) => (log ? s.min * Math.pow(s.max / s.min, p / 1000) : s.min + ((s.max - s.min) * p) / 1000);
    const toPosition = (v) => (log ? (1000 * Math.log(v / s.min)) / Math.log(s.max / s.min) : (1000 * (v - s.min)) / (s.max - s.min));
    slider.min = 0;
    slider.max = 1000;
    slider.value = toPosition(Number(number.value) || s.min);
    slider.addEventListener('input', () => {
        number.value = String(Number(toValue(Number(slider.value)).toPrecision(3)));
        set(number.value);
    });
    number.addEventListener('change', () => {
        slider.value = toPosition(Number(number.value));
        set(number.value);
    });
    wrap.append(slider, number);
    return wrap;
}

class ExerciseView {
    constructor(container, page, lecture) {
        this.container = container;
        this.page = page;
        this.lecture = lecture;
        this.exercise = null;
        this.target = null;     // the target's frame
        this.busy = false;      // a score in flight
        this.again = false;     // the state changed meanwhile
        this.revealed = false;  // "Reveal" pressed: the hidden values stay shown
        this.extra = page.extraArea;
        page.onStateChange(() => this.update());
    }

    async open(exercise) {
        this.exercise = exercise;
        this.revealed = false;
        const page = this.page;
        page.hideFigure();
        page.setState(exercise.start);
        this.buildSide();
        this.buildExtra();
        this.scoreLine.textContent = 'rendering the target…';
        this.target = null;
        window.shadelabExercises.lastScore = null;
        const args = page.State.fromFragment(exercise.target).toArgs();
        const target = await page.renderArgs(args);
        if (this.exercise !== exercise) return;  // another one opened meanwhile
        this.target = target;
        drawPixels(this.targetCanvas, this.target.width, this.target.height, this.target.pixels);
        this.update();
    }

    buildSide() {
        const ex = this.exercise;
        const side = element('div', {className: 'exercise'});
        side.append(element('h3', {text: ex.title}), element('p', {className: 'exercise-task', text: ex.task}));
        const controls = element('div', {className: 'exercise-controls'});
        for (const name of ex.vary) controls.append(varyControl(name, this.page));
        side.append(controls);
        const buttons = element('div', {className: 'buttons'});
        const hintText = element('p', {className: 'exercise-hint', text: ex.hint});
        hintText.hidden = true;
        // The hidden values as options, decoded: "light = position=-3,3,6 attenuation=0,0,0.25".
        const hidden = element('ul', {className: 'exercise-hidden'});
        for (const {name, value} of this.page.State.fromFragment(ex.hidden).pairs)
            hidden.append(element('li', {}, element('code', {text: value === null ? name : `${name} = ${value}`})));
        const reveal = element('div', {className: 'exercise-reveal', id: 'exercise-revealed'},
            element('p', {text: 'The hidden values:'}), hidden, element('p', {text: ex.reveal}));
        reveal.hidden = !this.revealed;
        if (ex.hint) {
            const hint = element('button', {type: 'button', text: 'Hint'});
            hint.addEventListener('click', () => { hintText.hidden = false; });
            buttons.append(hint);
        }
        const show = element('button', {type: 'button', id: 'exercise-reveal', text: 'Reveal'});
        show.addEventListener('click', () => { this.revealed = true; reveal.hidden = false; });
        const solve = element('button', {type: 'button', id: 'exercise-solve', text: 'Set the solution'});
        solve.addEventListener('click', () => { this.revealed = true; this.page.setState(ex.solution); this.buildSide(); });
        const restart = element('button', {type: 'button', text: 'Start again'});
        restart.addEventListener('click', () => { this.page.setState(ex.start); this.buildSide(); });
        const close = element('button', {type: 'button', text: 'Close'});
        close.addEventListener('click', () => this.close());
        buttons.append(show, solve, restart, close);
        side.append(buttons, hintText, reveal);
        if (this.side) this.side.replaceWith(side);
        else this.container.append(side);
        this.side = side;
    }

    buildExtra() {
        this.targetCanvas = element('canvas', {id: 'exercise-target', 'aria-label': 'the target image'});
        this.differenceCanvas = element('canvas', {id: 'exercise-difference',
                                                   'aria-label': 'the difference image, |target - yours| amplified'});
        this.scoreLine = element('p', {className: 'exercise-score', id: 'exercise-score', 'aria-live': 'polite'});
        this.extra.replaceChildren(
            element('div', {className: 'exercise-images'},
                element('figure', {}, this.targetCanvas, element('figcaption', {text: 'target'})),
                element('figure', {}, this.differenceCanvas,
                        element('figcaption', {text: 'difference (×16; black where they match)'}))),
            this.scoreLine);
        this.extra.hidden = false;
    }

    close() {
        this.exercise = null;
        this.target = null;
        this.extra.hidden = true;
        this.extra.replaceChildren();
        if (this.side) this.side.remove();
        this.side = null;
        window.shadelabExercises.lastScore = null;
    }

    // Renders the student's state and scores it against the target; one at a time, the newest
    // state last.
    async update() {
        if (!this.exercise || !this.target) return;
        if (this.busy) {
            this.again = true;
            return;
        }
        this.busy = true;
        try {
            do {
                this.again = false;
                const target = this.target;
                if (!target) break;  // a target being rendered: open() calls update() with it
                const frame = await this.page.renderArgs(this.page.state().toArgs());
                const reply = await this.lecture.request({type: 'score', target: target.pixels.slice(0),
                    attempt: frame.pixels, width: frame.width, height: frame.height}, [frame.pixels]);
                if (!this.exercise) return;
                // Another exercise opened meanwhile: this score is of the old one.
                if (target !== this.target) {
                    this.again = true;
                    continue;
                }
                this.show(reply.score, reply.difference, frame.width, frame.height);
            } while (this.again);
        } catch (error) {
            if (this.scoreLine) this.scoreLine.textContent = error.message;
        } finally {
            this.busy = false;
        }
    }

    show(score, difference, width, height) {
        window.shadelabExercises.lastScore = score;
        if (!score.same_size) {
            this.scoreLine.textContent = `Your image is ${width}x${height}, the target ${this.target.width}x${this.target.height}: set the same size to compare.`;
            return;
        }
        drawPixels(this.differenceCanvas, width, height, difference);
        const text = `Score ${score.matching.toFixed(1)} %: the share of pixels within 2 levels of the target in every channel. ` +
                     `Mean difference ${score.mean_absolute.toFixed(2)} levels of 255, largest ${score.max}.`;
        const verdict = score.exact ? 'Exact match! ' : score.matching >= 100 ? 'Matched, within 2 levels everywhere. ' : '';
        this.scoreLine.textContent = verdict + text;
        this.scoreLine.classList.toggle('is-solved', score.matching >= 100);
    }
}

export async function mount(container, page) {
    const base = new URL('files/exercises/', document.baseURI);
    const response = await fetch(new URL('index.json', base));
    if (!response.ok) throw new Error(`files/exercises/index.json: ${response.status}`);
    const names = await response.json();
    const lecture = new LectureWorker();
    const exercises = [];
    for (const name of names) {
        const text = await (await fetch(new URL(name, base))).text();
        const reply = await lecture.request({type: 'exercise', text, path: `exercises/${name}`});
        exercises.push(reply.exercise);
    }
    addStyle();
    const view = new ExerciseView(container, page, lecture);
    container.append(element('h2', {text: 'Exercises'}),
                     element('p', {className: 'hint',
                                   text: 'Match the target: it was rendered with some parameters hidden. Change them ' +
                                         'here (or anything in Explore) until the difference image is black.'}));
    const list = element('ul', {className: 'exercise-list'});
    for (const exercise of exercises) {
        const button = element('button', {type: 'button', 'data-exercise': exercise.name, text: exercise.title});
        button.addEventListener('click', () => view.open(exercise));
        list.append(element('li', {}, button));
    }
    container.append(list);
    // For the browser test: the exercises, opening one, and the last score shown.
    window.shadelabExercises = {
        exercises,
        open: (name) => view.open(exercises.find((e) => e.name === name)),
        lastScore: null,
    };
}
