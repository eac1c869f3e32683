// Mouse, touch, pen and keyboard on the image, as the viewer's orbit camera moves
// (viewer/orbit_camera.h, run in the module so both cameras agree to the bit):
//   drag                          orbit
//   shift / right / middle drag   pan        two fingers: pan with their midpoint, pinch: zoom
//   wheel                         zoom
//   click (no drag), or Enter     explain the pixel (the one under the keyboard cursor)
//   arrows (shift: pan), + / -    orbit, zoom from the keyboard
// Deltas are in image pixels (the canvas may be scaled by CSS), and are summed while the
// worker is busy so that no motion is lost and none is queued up.

// Clicks that moved less than this many CSS pixels are clicks, not drags.
const kClickSlop = 4;
// Wheel: one notch (deltaY 100 in pixel mode) is one zoom step of the orbit camera.
const kWheelPixelsPerStep = 100;
// The orbit camera's zoom factor per step (OrbitCamera::kZoomPerStep): a pinch to twice the
// spread is log(2) / -log(0.9) steps.
const kZoomPerStep = 0.9;
const kKeyOrbitPixels = 15;

export class CameraControl {
    // canvas: the image; move(op, dx, dy): called with summed deltas, op 'orbit' | 'pan' |
    // 'zoom'; explain(x, y): a click at image pixel (x, y).
    constructor(canvas, {move, explain}) {
        this.canvas = canvas;
        this.move = move;
        this.explain = explain;
        this.pointers = new Map();  // pointerId -> {x, y, startX, startY, button, shift}
        this.pinch = null;          // {distance, midX, midY} of the two fingers
        this.dragged = false;
        this.cursor = null;         // the keyboard's pixel, for Enter
        canvas.style.touchAction = 'none';
        canvas.addEventListener('pointerdown', (e) => this.down(e));
        canvas.addEventListener('pointermove', (e) => this.moveEvent(e));
        canvas.addEventListener('pointerup', (e) => this.up(e));
        canvas.addEventListener('pointercancel', (e) => this.cancel(e));
        canvas.addEventListener('wheel', (e) => this.wheel(e), {passive: false});
        canvas.addEventListener('contextmenu', (e) => e.preventDefault());
        canvas.addEventListener('keydown', (e) => this.key(e));
    }

    // Image pixels per CSS pixel (the canvas is shown 1:1 unless the window is smaller).
    scale() {
        const rect = this.canvas.getBoundingClientRect();
        return rect.width > 0 ? this.canvas.width / rect.width : 1;
    }

    imagePixel(e) {
        const rect = this.canvas.getBoundingClientRect();
        const s = this.scale();
        return [Math.floor((e.clientX - rect.left) * s), Math.floor((e.clientY - rect.top) * s)];
    }

    down(e) {
        this.canvas.focus({preventScroll: true, focusVisible: false});
        this.canvas.setPointerCapture(e.pointerId);
        this.pointers.set(e.pointerId, {x: e.clientX, y: e.clientY, startX: e.clientX,
                                        startY: e.clientY, button: e.button, shift: e.shiftKey});
        if (this.pointers.size === 1) this.dragged = false;
        if (this.pointers.size === 2) {
            this.dragged = true;  // two fingers never explain
            this.pinch = this.spread();
        }
        e.preventDefault();
    }

    spread() {
        const [a, b] = [...this.pointers.values()];
        return {distance: Math.hypot(a.x - b.x, a.y - b.y), midX: (a.x + b.x) / 2,
                midY: (a.y + b.y) / 2};
    }

    moveEvent(e) {
        const p = this.pointers.get(e.pointerId);
        if (!p) return;
        const dx = e.clientX - p.x, dy = e.clientY - p.y;
        p.x = e.clientX;
        p.y = e.clientY;
        if (!this.dragged && Math.hypot(p.x - p.startX, p.y - p.startY) < kClickSlop) return;
        this.dragged = true;
        const s = this.scale();
        if (this.pointers.size >= 2) {
            const now = this.spread();
            if (this.pinch && this.pinch.distance > 0 && now.distance > 0)
                this.move('zoom', 0, Math.log(now.distance / this.pinch.distance) / -Math.log(kZoomPerStep));
            if (this.pinch)
                this.move('pan', (now.midX - this.pinch.midX) * s, (now.midY - this.pinch.midY) * s);
            this.pinch = now;
            return;
        }
        const pan = p.shift || e.shiftKey || p.button === 1 || p.button === 2;
        this.move(pan ? 'pan' : 'orbit', dx * s, dy * s);
    }

    up(e) {
        const p = this.pointers.get(e.pointerId);
        if (!p) return;
        this.pointers.delete(e.pointerId);
        if (this.pointers.size < 2) this.pinch = null;
        if (this.pointers.size === 0 && !this.dragged && p.button === 0) {
            const [x, y] = this.imagePixel(e);
            this.cursor = [x, y];
            this.explain(x, y);
        }
    }

    cancel(e) {
        this.pointers.delete(e.pointerId);
        this.pinch = null;
        this.dragged = true;
    }

    wheel(e) {
        e.preventDefault();
        // deltaMode 1 is lines, 2 pages (Firefox); a line is about 40 pixels.
        const pixels = e.deltaY * (e.deltaMode === 1 ? 40 : e.deltaMode === 2 ? 800 : 1);
        // Pinch on a touchpad comes as a wheel with ctrl: finer.
        this.move('zoom', 0, -pixels / (e.ctrlKey ? kWheelPixelsPerStep / 10 : kWheelPixelsPerStep));
    }

    key(e) {
        const step = kKeyOrbitPixels * (e.altKey ? 0.2 : 1);
        const arrows = {ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, -step],
                        ArrowDown: [0, step]};
        if (arrows[e.key]) {
            const [dx, dy] = arrows[e.key];
            this.move(e.shiftKey ? 'pan' : 'orbit', dx, dy);
        } else if (e.key === '+' || e.key === '=') {
            this.move('zoom', 0, 1);
        } else if (e.key === '-' || e.key === '_') {
            this.move('zoom', 0, -1);
        } else if (e.key === 'Enter' || e.key === ' ') {
            const [x, y] = this.cursor || [this.canvas.width >> 1, this.canvas.height >> 1];
            this.explain(x, y);
        } else {
            return;
        }
        e.preventDefault();
    }
}
