// The page's state: a `shadelab render` command line without -o, kept as an ordered list of
// (name, value) pairs. The URL fragment, the worker's request and the panel all read and write
// this one list (spec: "The state"). In the fragment it is `#name=value&name=value`, name being
// the flag without its dashes, plus `mesh` (the MESH argument) and `scene` (--scene FILE).
// A pair read from a fragment keeps its text as written until it changes, so a link read and
// written again is the same string, byte for byte.

// Characters left as they are in a fragment value: legal there (RFC 3986 fragment = pchar / "/"
// / "?"), and what render options are mostly made of ("sphere:8:16", "0.2,0.4,1", a light's
// "type=spot"). A value's '=' is unambiguous: a pair splits at its first '='.
const kPlainInFragment = /%(2C|3A|2F|40|21|28|29|2A|3D)/gi;

export function encodePart(text) {
    return encodeURIComponent(text).replace(kPlainInFragment, (m) => decodeURIComponent(m));
}

function decodePart(text) {
    try {
        return decodeURIComponent(text);
    } catch {
        return text;  // a stray '%' is taken as written
    }
}

// One pair: value null for a bare flag (`#srgb` -> --srgb). raw is the fragment text it came
// from, or null once it has been set from the page.
class Pair {
    constructor(name, value, raw = null) {
        this.name = name;
        this.value = value;
        this.raw = raw;
    }
    text() {
        if (this.raw !== null) return this.raw;
        // The name's '=' stays encoded: it is where the pair splits.
        const name = encodePart(this.name).replace(/=/g, '%3D');
        return this.value === null ? name : `${name}=${encodePart(this.value)}`;
    }
}

export class State {
    constructor(pairs = []) {
        this.pairs = pairs;
    }

    static fromFragment(fragment) {
        const text = fragment.startsWith('#') ? fragment.slice(1) : fragment;
        const pairs = [];
        for (const raw of text.split('&')) {
            if (raw === '') continue;
            const equals = raw.indexOf('=');
            if (equals < 0) pairs.push(new Pair(decodePart(raw), null, raw));
            else
                pairs.push(new Pair(decodePart(raw.slice(0, equals)),
                                    decodePart(raw.slice(equals + 1)), raw));
        }
        return new State(pairs);
    }

    // "#shading=flat&mesh=sphere:8:16"; "" for the empty state.
    toFragment() {
        const text = this.pairs.map((pair) => pair.text()).join('&');
        return text ? `#${text}` : '';
    }

    // The argv of `shadelab render` (without -o): mesh is the positional MESH argument, the
    // others are --name [value], in the state's order.
    toArgs() {
        const args = [];
        for (const {name, value} of this.pairs) {
            if (name === 'mesh') {
                args.push(value ?? '');
                continue;
            }
            args.push(`--${name}`);
            if (value !== null) args.push(value);
        }
        return args;
    }

    clone() {
        return new State(this.pairs.map((p) => new Pair(p.name, p.value, p.raw)));
    }

    has(name) {
        return this.pairs.some((p) => p.name === name);
    }

    // The value the command line would use: the last one given (a bare flag reads as "on").
    get(name) {
        for (let i = this.pairs.length - 1; i >= 0; --i)
            if (this.pairs[i].name === name) return this.pairs[i].value ?? 'on';
        return undefined;
    }

    // Sets name to value where it first stood (so the link keeps its order), else at the end;
    // any later copies go.
    set(name, value) {
        const at = this.pairs.findIndex((p) => p.name === name);
        if (at < 0) {
            this.pairs.push(new Pair(name, value));
            return;
        }
        this.pairs[at] = new Pair(name, value);
        this.pairs = this.pairs.filter((p, i) => i <= at || p.name !== name);
    }

    remove(name) {
        this.pairs = this.pairs.filter((p) => p.name !== name);
    }

    // Every --light value, in order.
    lights() {
        return this.pairs.filter((p) => p.name === 'light').map((p) => p.value ?? '');
    }

    // Replaces the lights by texts (where the first light stood, else at the end).
    setLights(texts) {
        const first = this.pairs.findIndex((p) => p.name === 'light');
        const rest = this.pairs.filter((p) => p.name !== 'light');
        const at = first < 0 ? rest.length : this.pairs.slice(0, first).filter((p) => p.name !== 'light').length;
        const lights = texts.map((text, i) => {
            const old = this.pairs.filter((p) => p.name === 'light')[i];
            return old && old.value === text ? old : new Pair('light', text);
        });
        rest.splice(at, 0, ...lights);
        this.pairs = rest;
    }
}

// A light's "key=value key=value" text as ordered [key, value] pairs (light_settings.h's
// splitLightText; the module reports what is wrong with it).
export function parseLight(text) {
    const items = [];
    for (const item of text.split(/[ \t]+/)) {
        if (item === '') continue;
        const equals = item.indexOf('=');
        if (equals <= 0) items.push([item, '']);
        else items.push([item.slice(0, equals), item.slice(equals + 1)]);
    }
    return items;
}

export function formatLight(items) {
    return items.map(([key, value]) => `${key}=${value}`).join(' ');
}

// The value of key in a light's items, or undefined.
export function lightValue(items, key) {
    const found = items.find(([k]) => k === key);
    return found ? found[1] : undefined;
}

// Sets (value a string) or removes (value undefined) key in a light's items, in place.
export function setLightValue(items, key, value) {
    const at = items.findIndex(([k]) => k === key);
    if (value === undefined) {
        if (at >= 0) items.splice(at, 1);
    } else if (at >= 0) {
        items[at] = [key, value];
    } else {
        items.push([key, value]);
    }
    return items;
}

// Which light keys a kind uses (scene_schema.cpp lightKindUsesKey): a key it does not use is an
// error in --light, so the panel neither shows nor keeps it.
export function lightKindUsesKey(kind, key) {
    if (key === 'position' || key === 'attenuation') return kind !== 'directional';
    if (key === 'direction') return kind !== 'point';
    if (key === 'cutoff' || key === 'exponent') return kind === 'spot';
    return true;
}

// The primitives a MESH argument may name instead of a file (mesh/primitives.cpp).
const kPrimitives = ['sphere', 'cube', 'plane', 'torus'];
export function isPrimitive(mesh) {
    return kPrimitives.includes(mesh.split(':')[0]);
}
