// The page's state (apps/web/page/state.js) under node: a URL fragment is the `shadelab render`
// command line the worker is sent, a link read and written again is the same string, and the
// panel's edits keep the order and the other options of a shared link.
import assert from 'node:assert/strict';
import {test} from 'node:test';

import {State, formatLight, lightValue, parseLight, setLightValue} from '../../apps/web/page/state.js';
import {readSceneText} from '../../apps/web/page/panel.js';

test('a fragment is the render command line, in its order', () => {
    const state = State.fromFragment('#shading=flat&mesh=sphere:8:16&ks=0.8&light=type=point%20position=1,2,3');
    assert.deepEqual(state.toArgs(),
                     ['--shading', 'flat', 'sphere:8:16', '--ks', '0.8', '--light', 'type=point position=1,2,3']);
    assert.deepEqual(State.fromFragment('#scene=gallery/01_diffuse.toml&srgb').toArgs(),
                     ['--scene', 'gallery/01_diffuse.toml', '--srgb']);
    assert.deepEqual(State.fromFragment('').toArgs(), []);
});

test('a link read and written again is the same string', () => {
    for (const fragment of ['#shading=flat&mesh=sphere:8:16&ks=0.8',
                            '#ks=0%2E8&light=type%3Dpoint%20position%3D1%2C2%2C3&light=type=directional%20direction=0,-1,0',
                            '#srgb&size=320x240&mesh=my%20mesh.obj&background=0,0,0,0.5', '']) {
        assert.equal(State.fromFragment(fragment).toFragment(), fragment);
    }
});

test('a value set by the page reads back as it was set', () => {
    const state = new State();
    const odd = ['a b&c#d%e=f+g.obj', 'type=spot position=0,2,0 direction=0,-1,0 cutoff=25', '1,0.5,0', '\u00e9t\u00e9.stl'];
    for (const value of odd) {
        state.set('mesh', value);
        const again = State.fromFragment(state.toFragment());
        assert.equal(again.get('mesh'), value);
        assert.deepEqual(again.toArgs(), [value]);
    }
    state.set('light', 'type=point position=1,2,3');
    assert.match(state.toFragment(), /light=type=point%20position=1,2,3$/);
});

test('set keeps an option where the link had it and drops its repeats', () => {
    const state = State.fromFragment('#ks=0.1&shading=flat&ks=0.2');
    assert.equal(state.get('ks'), '0.2');  // the last one wins, as on the command line
    state.set('ks', '0.9');
    assert.equal(state.toFragment(), '#ks=0.9&shading=flat');
    state.set('kd', '0.3');
    assert.equal(state.toFragment(), '#ks=0.9&shading=flat&kd=0.3');
    state.remove('shading');
    assert.equal(state.toFragment(), '#ks=0.9&kd=0.3');
    assert.equal(state.has('shading'), false);
    assert.equal(State.fromFragment('#srgb').get('srgb'), 'on');
});

test('lights are replaced where the first one stood', () => {
    const state = State.fromFragment('#ks=0.5&light=type=point%20position=1,2,3&kd=0.2&light=type=point%20position=0,0,5');
    assert.deepEqual(state.lights(), ['type=point position=1,2,3', 'type=point position=0,0,5']);
    state.setLights(['type=directional direction=0,-1,0']);
    assert.deepEqual(state.toArgs(), ['--ks', '0.5', '--light', 'type=directional direction=0,-1,0', '--kd', '0.2']);
    state.setLights([]);
    assert.deepEqual(state.toArgs(), ['--ks', '0.5', '--kd', '0.2']);
    state.setLights(['type=point position=1,1,1']);
    assert.deepEqual(state.toArgs(), ['--ks', '0.5', '--kd', '0.2', '--light', 'type=point position=1,1,1']);
});

test('a light text splits into its keys and back', () => {
    const items = parseLight('type=spot  position=0,2,0\tdirection=0,-1,0 cutoff=25');
    assert.deepEqual(items, [['type', 'spot'], ['position', '0,2,0'], ['direction', '0,-1,0'], ['cutoff', '25']]);
    assert.equal(lightValue(items, 'cutoff'), '25');
    setLightValue(items, 'cutoff', '40');
    setLightValue(items, 'direction', undefined);
    setLightValue(items, 'exponent', '8');
    assert.equal(formatLight(items), 'type=spot position=0,2,0 cutoff=40 exponent=8');
});

test('the scene file the module writes gives the panel its values', () => {
    // scene_writer.cpp's layout: top-level keys, tables, [[light]] and [[object]] arrays.
    const scene = readSceneText([
        '# Shadelab scene', 'ambient = [0.5, 0.55, 0.7]', '', '[output]', 'size = [800, 600]', 'srgb = false',
        '', '[render]', 'shading = "gouraud"', 'terms = ["ambient", "diffuse"]', '', '[camera]', 'fov = 40',
        '', '[[light]]', 'type = "point"', 'position = [-3, 4, 4]', 'diffuse = 1.5', '', '[[object]]',
        'mesh = "sphere:32:64"', 'translate = [1, 0, 0]', '[object.material]', 'ks = 0.25', '', '[[object]]',
        'mesh = "cube"', '[object.material]', 'ks = 0.75'].join('\n'));
    assert.equal(scene[''].ambient, '0.5,0.55,0.7');
    assert.equal(scene.output.size, '800x600');
    assert.equal(scene.output.srgb, 'off');
    assert.equal(scene.render.shading, 'gouraud');
    assert.equal(scene.render.terms, 'ambient,diffuse');
    assert.equal(scene.camera.fov, '40');
    assert.deepEqual(scene.lights, [{type: 'point', position: '-3,4,4', diffuse: '1.5'}]);
    assert.equal(scene.material.ks, '0.25');  // the first object's
});
