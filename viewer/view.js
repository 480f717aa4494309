// hal view's page script (docs/view.md). Reads the JSON in #hal-data (written
// by viewer/page.cpp), computes every joint's position by forward kinematics
// (the model of runtime/skeleton.hpp, in double precision), draws the
// figures with three.js and the atoms and curves on 2D canvases. What the
// tests read is on window.hal.
import * as THREE from 'three';

const KINETEME_COLOURS = { B: '#0072B2', G: '#009E73', R: '#D55E00', Y: '#F0E442', H: '#999999' };
const KINETEME_NAMES = { B: 'B: velocity +, acceleration +', G: 'G: velocity +, acceleration \u2212',
                         R: 'R: velocity \u2212, acceleration \u2212', Y: 'Y: velocity \u2212, acceleration +', H: 'H: hold' };
const MOTION_COLOURS = ['#0072B2', '#D55E00', '#009E73', '#CC79A7', '#E69F00', '#56B4E9', '#000000'];
const CONSTANT_COLOUR = '#E4E4E4';
const DEG = Math.PI / 180;
const GROUND = 6;  // the ground grid's radius, in skeleton sizes

// marks: milliseconds since the page's navigation started, for docs/view.md's load times
const hal = { ready: false, error: null, loadMs: null, motions: [], selected: null, curve: null, marks: { module: performance.now() } };
window.hal = hal;

// ---- data ---------------------------------------------------------------

function decodeBase64(text) {
    if (typeof Uint8Array.fromBase64 === 'function') return Uint8Array.fromBase64(text);
    const binary = atob(text);
    const bytes = new Uint8Array(binary.length);
    for (let i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);
    return bytes;
}

function float32s(text) {
    const bytes = decodeBase64(text);
    // little-endian float32, as page.cpp writes them (every platform a browser runs on is little-endian)
    return new Float32Array(bytes.buffer, bytes.byteOffset, bytes.byteLength / 4);
}

// ---- forward kinematics: runtime/forward_kinematics.cpp ---------------------

// R = R(axes[0], a0) * R(axes[1], a1) * R(axes[2], a2), column vectors, row-major out.
function axisRotation(axis, degrees, out) {
    const c = Math.cos(degrees * DEG), s = Math.sin(degrees * DEG);
    if (axis === 0) out.set([1, 0, 0, 0, c, -s, 0, s, c]);
    else if (axis === 1) out.set([c, 0, s, 0, 1, 0, -s, 0, c]);
    else out.set([c, -s, 0, s, c, 0, 0, 0, 1]);
}

function multiply(a, b, out) {  // 3x3 row-major; out may not alias a or b
    for (let r = 0; r < 3; ++r)
        for (let c = 0; c < 3; ++c)
            out[3 * r + c] = a[3 * r] * b[c] + a[3 * r + 1] * b[3 + c] + a[3 * r + 2] * b[6 + c];
}

class Kinematics {
    constructor(skeleton) {
        const joints = skeleton.joints;
        this.count = joints.length;
        this.names = joints.map(j => j.name);
        this.parent = Int32Array.from(joints.map(j => j.parent));
        this.offset = Float64Array.from(joints.flatMap(j => j.offset));
        this.channels = joints.map(j => Int8Array.from(j.channels));
        this.start = new Int32Array(joints.length);
        let at = 0;
        joints.forEach((j, k) => { this.start[k] = at; at += j.channels.length; });
        this.channelCount = at;
        this.axes = joints.map(j => Int8Array.from([...j.order].map(ch => 'XYZ'.indexOf(ch))));
        this.pre = joints.map(j => j.pre ? Float64Array.from(j.pre) : null);
        this.preT = this.pre.map(p => p ? Float64Array.from([p[0], p[3], p[6], p[1], p[4], p[7], p[2], p[5], p[8]]) : null);
        this.ends = [];  // [joint, x, y, z]
        joints.forEach((j, k) => { if (j.end) this.ends.push([k, ...j.end]); });
        this.m1 = new Float64Array(9); this.m2 = new Float64Array(9); this.m3 = new Float64Array(9);
        this.local = new Float64Array(9);
    }

    // Positions (3 per joint) and world rotations (9 per joint, row-major)
    // for the frame starting at values[base]; values null: the rest pose.
    pose(values, base, pos, rot, ends) {
        const { m1, m2, m3, local } = this;
        const t = [0, 0, 0], angles = [0, 0, 0];
        for (let j = 0; j < this.count; ++j) {
            t[0] = this.offset[3 * j]; t[1] = this.offset[3 * j + 1]; t[2] = this.offset[3 * j + 2];
            angles[0] = angles[1] = angles[2] = 0;
            const ch = this.channels[j];
            if (values)
                for (let c = 0; c < ch.length; ++c) {
                    const v = values[base + this.start[j] + c];
                    if (ch[c] >= 3) angles[ch[c] - 3] = v;
                    else t[ch[c]] = v;  // position channels replace the offset
                }
            const ax = this.axes[j];
            axisRotation(ax[0], angles[ax[0]], m1);
            axisRotation(ax[1], angles[ax[1]], m2);
            multiply(m1, m2, m3);
            axisRotation(ax[2], angles[ax[2]], m1);
            multiply(m3, m1, local);
            if (this.pre[j]) {
                multiply(this.pre[j], local, m3);
                multiply(m3, this.preT[j], local);
            }
            const p = this.parent[j];
            if (p < 0) {
                pos[3 * j] = t[0]; pos[3 * j + 1] = t[1]; pos[3 * j + 2] = t[2];
                rot.set(local, 9 * j);
            } else {
                for (let r = 0; r < 3; ++r)
                    pos[3 * j + r] = pos[3 * p + r] + rot[9 * p + 3 * r] * t[0] + rot[9 * p + 3 * r + 1] * t[1] + rot[9 * p + 3 * r + 2] * t[2];
                multiply(rot.subarray(9 * p, 9 * p + 9), local, m3);
                rot.set(m3, 9 * j);
            }
        }
        if (ends)
            this.ends.forEach(([j, x, y, z], e) => {
                for (let r = 0; r < 3; ++r)
                    ends[3 * e + r] = pos[3 * j + r] + rot[9 * j + 3 * r] * x + rot[9 * j + 3 * r + 1] * y + rot[9 * j + 3 * r + 2] * z;
            });
    }
}

// ---- the motions ----------------------------------------------------------

class Motion {
    constructor(data, index) {
        this.data = data;
        this.index = index;
        this.name = data.name;
        this.role = data.role;
        this.rate = data.rate;
        this.frames = data.frames;
        this.height = data.height > 0 ? data.height : 1;
        this.colour = MOTION_COLOURS[index % MOTION_COLOURS.length];
        this.kin = new Kinematics(data.skeleton);
        this.values = float32s(data.values);
        this.stride = data.channels;
        this.duration = this.frames > 1 ? (this.frames - 1) / this.rate : 0;
        this.pos = new Float64Array(3 * this.kin.count);
        this.rot = new Float64Array(9 * this.kin.count);
        this.ends = new Float64Array(3 * this.kin.ends.length);
        this.frame = -1;
        this.script = data.script;
        if (this.script) {
            for (const track of this.script.tracks) {
                // atom borders in seconds, and the script's values there
                const borders = [0], values = [track.initial];
                let frames = 0, value = track.initial;
                track.frames.forEach((f, a) => {
                    frames += f; value += track.displacements[a];
                    borders.push(frames / this.script.rate); values.push(value);
                });
                track.borders = borders;
                track.borderValues = values;
            }
        }
        // the root on the first frame, and the lowest point of the clip, anchor the figure on the grid
        const first = new Float64Array(3 * this.kin.count);
        this.kin.pose(this.frames ? this.values : null, 0, first, new Float64Array(9 * this.kin.count), null);
        this.root0 = [first[0], first[1], first[2]];
    }

    frameAt(time) {
        if (this.frames <= 1) return 0;
        return Math.max(0, Math.min(this.frames - 1, Math.floor(time * this.rate + 1e-6)));
    }

    poseAt(frame) {
        if (frame !== this.frame) {
            this.kin.pose(this.frames ? this.values : null, frame * this.stride, this.pos, this.rot, this.ends);
            this.frame = frame;
        }
    }

    // Positions of every joint on `frame`, a fresh array (for the tests).
    positions(frame) {
        const pos = new Float64Array(3 * this.kin.count), rot = new Float64Array(9 * this.kin.count);
        this.kin.pose(this.frames ? this.values : null, frame * this.stride, pos, rot, null);
        const out = [];
        for (let j = 0; j < this.kin.count; ++j) out.push([pos[3 * j], pos[3 * j + 1], pos[3 * j + 2]]);
        return out;
    }

    column(c) {
        const out = new Float64Array(this.frames);
        for (let f = 0; f < this.frames; ++f) out[f] = this.values[f * this.stride + c];
        return out;
    }
}

// ---- the 3D view ----------------------------------------------------------

class Scene3D {
    constructor(canvas, motions, options) {
        this.canvas = canvas;
        this.motions = motions;
        this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: false });
        this.renderer.setPixelRatio(window.devicePixelRatio || 1);
        this.scene = new THREE.Scene();
        this.scene.background = new THREE.Color('#f4f5f7');
        this.camera = new THREE.PerspectiveCamera(35, 1, 0.01, 1000);
        this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8d8d8d, 2.0));
        const sun = new THREE.DirectionalLight(0xffffff, 1.6);
        sun.position.set(2, 4, 3);
        this.scene.add(sun);
        this.grid = this.ground();
        this.scene.add(this.grid);
        this.up = options.up;
        this.layout = options.layout;
        this.follow = true;
        this.bone = new THREE.CylinderGeometry(1, 1, 1, 10, 1, false);
        this.ball = new THREE.SphereGeometry(1, 12, 8);
        this.figures = motions.map(m => this.figure(m));
        // camera: spherical coordinates about a target, in scene units (one unit: a skeleton's size)
        this.orbit = { theta: 0.55, phi: 1.3, radius: 2.7 + 0.7 * (this.layout === 'side' ? motions.length - 1 : 0), target: new THREE.Vector3(0, 0.45, 0), pan: new THREE.Vector3() };
        this.placeFigures();
        this.controls();
        this.resize();
    }

    // The ground: grid lines every quarter of a skeleton's size, a darker one
    // every whole size, fading out with distance. Short segments, not whole
    // lines: software renderers clip lines that pass behind the camera badly,
    // and lines (unlike a textured plane) cost only the pixels they cover.
    ground() {
        const R = GROUND, step = 0.25, n = Math.round(R / step), points = [], colours = [];
        const background = new THREE.Color('#f4f5f7'), minor = new THREE.Color('#d5d9df'), major = new THREE.Color('#aeb4bd');
        const c = new THREE.Color();
        const add = (x, z, base) => {
            const fade = Math.min(1, Math.hypot(x, z) / R);
            c.copy(base).lerp(background, fade * fade);
            points.push(x, 0, z);
            colours.push(c.r, c.g, c.b);
        };
        for (let i = -n; i <= n; ++i) {
            const base = i % 4 === 0 ? major : minor, u = i * step;
            for (let k = -n; k < n; ++k) {
                const a = k * step, b = (k + 1) * step;
                if (Math.hypot(u, a) > R && Math.hypot(u, b) > R) continue;
                add(u, a, base); add(u, b, base);
                add(a, u, base); add(b, u, base);
            }
        }
        const geometry = new THREE.BufferGeometry();
        geometry.setAttribute('position', new THREE.Float32BufferAttribute(points, 3));
        geometry.setAttribute('color', new THREE.Float32BufferAttribute(colours, 3));
        return new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ vertexColors: true }));
    }

    figure(m) {
        const material = new THREE.MeshLambertMaterial({ color: m.colour });
        // overlaid on its reconstruction, a capture is a wider, translucent ghost around it
        const ghost = new THREE.MeshLambertMaterial({ color: m.colour, transparent: true, opacity: 0.35, depthWrite: false });
        const bones = [];
        for (let j = 0; j < m.kin.count; ++j) if (m.kin.parent[j] >= 0) bones.push([m.kin.parent[j], j, false]);
        m.kin.ends.forEach(([j, x, y, z], e) => { if (x * x + y * y + z * z > 0) bones.push([j, e, true]); });
        const group = new THREE.Group();
        group.matrixAutoUpdate = false;
        const sticks = new THREE.InstancedMesh(this.bone, material, Math.max(1, bones.length));
        const balls = new THREE.InstancedMesh(this.ball, material, m.kin.count);
        sticks.frustumCulled = balls.frustumCulled = false;
        group.add(sticks, balls);
        this.scene.add(group);
        return { motion: m, group, sticks, balls, bones, material, ghost, size: 0.011 * m.height, radius: 0.011 * m.height };
    }

    // Each figure's matrix: file units -> scene (Y up, one unit per skeleton size),
    // its first root position over the origin, its lowest point on the grid.
    placeFigures() {
        const n = this.figures.length;
        this.figures.forEach((fig, i) => {
            const m = fig.motion, s = 1 / m.height;
            const up = this.up === 'z' ? 2 : 1;
            const ground = m.data.bounds.min[up];
            const axes = new THREE.Matrix4();
            if (this.up === 'z') axes.set(1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1);  // (x, y, z) -> (x, z, -y)
            const anchor = [...m.root0];
            anchor[up] = ground;
            const offset = this.layout === 'side' ? (i - (n - 1) / 2) * 1.1 : 0;
            const matrix = new THREE.Matrix4().makeTranslation(offset, 0, 0)
                .multiply(new THREE.Matrix4().makeScale(s, s, s))
                .multiply(axes)
                .multiply(new THREE.Matrix4().makeTranslation(-anchor[0], -anchor[1], -anchor[2]));
            fig.group.matrix.copy(matrix);
            fig.group.matrixWorldNeedsUpdate = true;
            const ghost = this.layout === 'overlay' && this.motions.some(o => o.data.reference === m.index);
            fig.sticks.material = fig.balls.material = ghost ? fig.ghost : fig.material;
            fig.sticks.renderOrder = fig.balls.renderOrder = ghost ? 1 : 0;
            fig.radius = (ghost ? 1.6 : 1) * fig.size;
        });
        this.posed = false;
    }

    pose() {
        const a = new THREE.Vector3(), b = new THREE.Vector3(), d = new THREE.Vector3();
        const q = new THREE.Quaternion(), yAxis = new THREE.Vector3(0, 1, 0), scale = new THREE.Vector3(), matrix = new THREE.Matrix4();
        for (const fig of this.figures) {
            const m = fig.motion, r = fig.radius;
            fig.bones.forEach(([from, to, end], k) => {
                a.fromArray(m.pos, 3 * from);
                b.fromArray(end ? m.ends : m.pos, 3 * to);
                d.subVectors(b, a);
                const length = d.length();
                if (length > 0) q.setFromUnitVectors(yAxis, d.divideScalar(length));
                else q.identity();
                scale.set(r, length, r);
                matrix.compose(a.add(b).multiplyScalar(0.5), q, scale);
                fig.sticks.setMatrixAt(k, matrix);
            });
            q.identity();
            for (let j = 0; j < m.kin.count; ++j) {
                a.fromArray(m.pos, 3 * j);
                scale.setScalar(1.6 * r);
                matrix.compose(a, q, scale);
                fig.balls.setMatrixAt(j, matrix);
            }
            fig.sticks.instanceMatrix.needsUpdate = true;
            fig.balls.instanceMatrix.needsUpdate = true;
        }
    }

    // The scene position of motion m's root on its current frame.
    rootInScene(fig) {
        fig.group.updateMatrixWorld();
        return new THREE.Vector3().fromArray(fig.motion.pos, 0).applyMatrix4(fig.group.matrixWorld);
    }

    updateCamera() {
        const o = this.orbit;
        const target = o.target.clone();
        if (this.follow && this.figures.length) {
            const c = new THREE.Vector3();
            for (const fig of this.figures) c.add(this.rootInScene(fig));
            c.divideScalar(this.figures.length);
            target.x = c.x; target.z = c.z;
        }
        target.add(o.pan);
        const p = new THREE.Vector3().setFromSphericalCoords(o.radius, o.phi, o.theta).add(target);
        this.camera.position.copy(p);
        this.camera.lookAt(target);
        // the ground moves in whole units under the camera, so it looks fixed
        this.grid.position.set(Math.round(target.x), 0, Math.round(target.z));
    }

    render() {
        this.pose();
        this.updateCamera();
        this.renderer.render(this.scene, this.camera);
    }

    resize() {
        const w = this.canvas.clientWidth || 800, h = this.canvas.clientHeight || 450;
        this.renderer.setSize(w, h, false);
        this.camera.aspect = w / h;
        this.camera.updateProjectionMatrix();
    }

    controls() {
        const c = this.canvas, o = this.orbit;
        let drag = null;
        c.addEventListener('contextmenu', e => e.preventDefault());
        c.addEventListener('pointerdown', e => {
            drag = { x: e.clientX, y: e.clientY, pan: e.shiftKey || e.button === 2 };
            c.setPointerCapture(e.pointerId);
        });
        c.addEventListener('pointermove', e => {
            if (!drag) return;
            const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
            drag.x = e.clientX; drag.y = e.clientY;
            if (drag.pan) {
                const k = o.radius / c.clientHeight;
                const right = new THREE.Vector3().setFromMatrixColumn(this.camera.matrix, 0);
                const up = new THREE.Vector3().setFromMatrixColumn(this.camera.matrix, 1);
                o.pan.addScaledVector(right, -dx * k).addScaledVector(up, dy * k);
            } else {
                o.theta -= dx * 0.008;
                o.phi = Math.min(Math.PI - 0.05, Math.max(0.05, o.phi - dy * 0.008));
            }
            this.onChange();
        });
        const end = () => { drag = null; };
        c.addEventListener('pointerup', end);
        c.addEventListener('pointercancel', end);
        c.addEventListener('wheel', e => {
            e.preventDefault();
            o.radius = Math.min(100, Math.max(0.3, o.radius * Math.exp(e.deltaY * 0.001)));
            this.onChange();
        }, { passive: false });
    }

    // Where motion m's joints are drawn: their box in page CSS pixels.
    screenBox(index) {
        const fig = this.figures[index], m = fig.motion;
        this.updateCamera();
        this.camera.updateMatrixWorld();
        fig.group.updateMatrixWorld();
        const rect = this.canvas.getBoundingClientRect();
        const v = new THREE.Vector3();
        let left = Infinity, top = Infinity, right = -Infinity, bottom = -Infinity;
        for (let j = 0; j < m.kin.count; ++j) {
            v.fromArray(m.pos, 3 * j).applyMatrix4(fig.group.matrixWorld).project(this.camera);
            const x = rect.left + (v.x + 1) / 2 * rect.width, y = rect.top + (1 - v.y) / 2 * rect.height;
            left = Math.min(left, x); right = Math.max(right, x); top = Math.min(top, y); bottom = Math.max(bottom, y);
        }
        return { left, top, right, bottom };
    }
}

// ---- the timelines and the curve --------------------------------------------

const ROW = 14, BAR = 10, AXIS = 18, GUTTER = 150, RIGHT = 12;

function setupCanvas(canvas, cssHeight) {
    const ratio = window.devicePixelRatio || 1;
    const width = canvas.parentElement.clientWidth || 800;
    canvas.style.height = cssHeight + 'px';
    canvas.width = Math.round(width * ratio);
    canvas.height = Math.round(cssHeight * ratio);
    const g = canvas.getContext('2d');
    g.setTransform(ratio, 0, 0, ratio, 0, 0);
    return { g, width };
}

function niceStep(span, pixels, minGap) {
    const raw = span * minGap / Math.max(1, pixels);
    const p = Math.pow(10, Math.floor(Math.log10(raw)));
    for (const k of [1, 2, 5, 10]) if (k * p >= raw) return k * p;
    return 10 * p;
}

function timeAxis(g, x0, x1, y, duration) {
    g.fillStyle = '#666';
    g.strokeStyle = '#ccc';
    g.font = '10px system-ui, sans-serif';
    g.textAlign = 'center';
    g.textBaseline = 'alphabetic';
    const step = niceStep(duration || 1, x1 - x0, 60);
    for (let t = 0; t <= duration + 1e-9; t += step) {
        const x = x0 + (duration > 0 ? t / duration : 0) * (x1 - x0);
        g.beginPath(); g.moveTo(x + 0.5, y - 4); g.lineTo(x + 0.5, y); g.stroke();
        g.fillText(`${+t.toFixed(3)} s`, x, y - 6);
    }
}

class Timeline {
    constructor(view, motion) {
        this.view = view;
        this.motion = motion;
        this.tracks = motion.script.tracks;
        const box = document.createElement('div');
        box.className = 'timeline';
        const atoms = this.tracks.reduce((n, t) => n + t.frames.length, 0);
        const h = document.createElement('h2');
        h.innerHTML = `<span class="swatch" style="background:${motion.colour}"></span> `;
        h.append(`${motion.name}: ${motion.role === 'capture' ? 'analysis' : 'script'}` +
                 `${this.motion.script.action ? ` (action ${this.motion.script.action})` : ''}, ${this.tracks.length} tracks, ${atoms} atoms \u2014 click a track for its curve`);
        const legend = document.createElement('div');
        legend.className = 'legend';
        for (const k of 'BGRYH') legend.insertAdjacentHTML('beforeend', `<span class="key"><i style="background:${KINETEME_COLOURS[k]}"></i>${KINETEME_NAMES[k]}</span>`);
        legend.insertAdjacentHTML('beforeend', `<span class="key"><i style="background:${CONSTANT_COLOUR}"></i>constant</span>`);
        const plot = document.createElement('div');
        plot.className = 'plot';
        this.canvas = document.createElement('canvas');
        this.playhead = document.createElement('div');
        this.playhead.className = 'playhead';
        plot.append(this.canvas, this.playhead);
        this.rows = document.createElement('div');
        this.rows.className = 'rows';
        this.rows.append(plot);
        box.append(h, legend, this.rows);
        document.getElementById('timelines').append(box);
        this.canvas.addEventListener('click', e => {
            const r = this.canvas.getBoundingClientRect();
            const row = Math.floor((e.clientY - r.top - AXIS) / ROW);
            if (row >= 0 && row < this.tracks.length) view.select(motion.index, row);
        });
        this.draw();
    }

    x(t) { return GUTTER + (this.view.duration > 0 ? t / this.view.duration : 0) * (this.width - GUTTER - RIGHT); }

    draw() {
        const { g, width } = setupCanvas(this.canvas, AXIS + ROW * this.tracks.length + 2);
        this.width = width;
        timeAxis(g, this.x(0), this.x(this.view.duration), AXIS - 2, this.view.duration);
        g.font = '11px system-ui, sans-serif';
        g.textAlign = 'right';
        g.textBaseline = 'middle';
        const selected = this.view.selectedTrack;
        this.tracks.forEach((track, row) => {
            const y = AXIS + row * ROW;
            if (selected && selected.motion === this.motion.index && selected.track === row) {
                g.fillStyle = '#fde7f3';
                g.fillRect(0, y, width, ROW);
            } else if (row % 2) {
                g.fillStyle = '#f7f7f7';
                g.fillRect(0, y, width, ROW);
            }
            g.fillStyle = '#333';
            g.fillText(track.name, GUTTER - 6, y + ROW / 2, GUTTER - 10);
            const top = y + (ROW - BAR) / 2;
            if (track.frames.length === 0) {
                g.fillStyle = CONSTANT_COLOUR;
                g.fillRect(this.x(0), top, this.x(this.motion.duration) - this.x(0), BAR);
                return;
            }
            for (let a = 0; a < track.frames.length; ++a) {
                const x0 = this.x(track.borders[a]), x1 = this.x(track.borders[a + 1]);
                g.fillStyle = KINETEME_COLOURS[track.kinetemes[a]] || '#999';
                g.fillRect(x0, top, Math.max(0.5, x1 - x0), BAR);
            }
            // borders, where there is room for them
            const minWidth = (this.x(this.motion.duration) - this.x(0)) / Math.max(1, track.frames.length);
            if (minWidth >= 4) {
                g.fillStyle = '#ffffff';
                for (let a = 1; a < track.frames.length; ++a) g.fillRect(this.x(track.borders[a]) - 0.5, top, 1, BAR);
            }
        });
        this.place(this.view.time);
    }

    place(time) { this.playhead.style.left = `${this.x(time)}px`; }

    // The point in the middle of a track's row, in the viewport, scrolled
    // into view (the tests click it).
    point(row) {
        this.rows.scrollTop = AXIS + row * ROW - this.rows.clientHeight / 2;
        const box = this.rows.getBoundingClientRect();
        window.scrollBy(0, box.top - Math.max(0, (window.innerHeight - box.height) / 2));
        const r = this.canvas.getBoundingClientRect();
        return { x: r.left + (this.x(0) + this.x(this.motion.duration)) / 2, y: r.top + AXIS + row * ROW + ROW / 2 };
    }
}

class CurvePanel {
    constructor(view) {
        this.view = view;
        this.section = document.getElementById('curve');
        this.canvas = document.getElementById('curve-canvas');
        this.playhead = document.getElementById('curve-playhead');
        this.title = document.getElementById('curve-title');
        this.legend = document.getElementById('curve-legend');
        this.series = null;
    }

    show(motion, track) {
        const series = [];
        if (track.column >= 0) {
            series.push({ label: `${motion.role === 'capture' ? 'capture' : 'compiled'} (${motion.name})`, colour: motion.colour, values: motion.column(track.column), rate: motion.rate });
            const ref = motion.data.reference >= 0 ? this.view.motions[motion.data.reference] : null;
            if (ref) series.push({ label: `original capture (${ref.name})`, colour: ref.colour, values: ref.column(track.column), rate: ref.rate, under: true });
        }
        this.motion = motion;
        this.track = track;
        this.series = series;
        this.section.hidden = false;
        const unit = track.kind === 'rotation' ? 'degrees' : 'length units';
        this.title.textContent = `${track.name} \u2014 ${motion.name}, ${track.frames.length} atoms (${unit})`;
        this.legend.innerHTML = '';
        for (const s of [...series].reverse()) this.legend.insertAdjacentHTML('beforeend', `<span class="key"><i class="line" style="background:${s.colour}"></i></span>`);
        [...this.legend.children].forEach((el, k) => el.append([...series].reverse()[k].label));
        this.legend.insertAdjacentHTML('beforeend', '<span class="key"><i class="line" style="background:#999"></i>atom borders, \u25cf the script\u2019s values there</span>');
        this.draw();
        hal.curve = { motion: motion.index, track: track.name, series: series.map(s => ({ label: s.label, colour: s.colour, frames: s.values.length })) };
    }

    draw() {
        if (!this.series) return;
        const height = 220, { g, width } = setupCanvas(this.canvas, height);
        this.width = width;
        const track = this.track, duration = this.view.duration;
        const x0 = 60, x1 = width - RIGHT, top = 22, bottom = height - 22;
        this.x = t => x0 + (duration > 0 ? t / duration : 0) * (x1 - x0);
        let lo = Infinity, hi = -Infinity;
        for (const s of this.series) for (const v of s.values) { if (v < lo) lo = v; if (v > hi) hi = v; }
        for (const v of track.borderValues) { if (v < lo) lo = v; if (v > hi) hi = v; }
        if (!(hi > lo)) { lo -= 1; hi += 1; }
        const pad = 0.06 * (hi - lo);
        lo -= pad; hi += pad;
        const y = v => bottom - (v - lo) / (hi - lo) * (bottom - top);
        timeAxis(g, x0, x1, top - 2, duration);
        // value axis
        g.font = '10px system-ui, sans-serif';
        g.textAlign = 'right';
        g.textBaseline = 'middle';
        const step = niceStep(hi - lo, bottom - top, 28);
        for (let v = Math.ceil(lo / step) * step; v <= hi; v += step) {
            g.strokeStyle = '#eee';
            g.beginPath(); g.moveTo(x0, Math.round(y(v)) + 0.5); g.lineTo(x1, Math.round(y(v)) + 0.5); g.stroke();
            g.fillStyle = '#666';
            g.fillText(`${+v.toFixed(6)}`, x0 - 4, y(v));
        }
        // atom borders and the kinetemes' strip under the plot
        for (let a = 0; a < track.borders.length; ++a) {
            const x = Math.round(this.x(track.borders[a])) + 0.5;
            g.strokeStyle = '#bbb';
            g.beginPath(); g.moveTo(x, top); g.lineTo(x, bottom); g.stroke();
            if (a < track.frames.length) {
                g.fillStyle = KINETEME_COLOURS[track.kinetemes[a]] || '#999';
                g.fillRect(this.x(track.borders[a]), bottom + 4, Math.max(0.5, this.x(track.borders[a + 1]) - this.x(track.borders[a])), 6);
            }
        }
        // the curves: every frame, or each pixel column's range when frames outnumber pixels
        for (const s of [...this.series].sort((p, q) => (q.under ? 1 : 0) - (p.under ? 1 : 0))) {
            g.strokeStyle = s.colour;
            g.lineWidth = s.under ? 2.5 : 1.5;
            g.globalAlpha = s.under ? 0.55 : 1;
            g.beginPath();
            const n = s.values.length, columns = Math.max(1, Math.round(x1 - x0));
            if (n <= 2 * columns) {
                for (let f = 0; f < n; ++f) {
                    const px = this.x(f / s.rate), py = y(s.values[f]);
                    if (f) g.lineTo(px, py); else g.moveTo(px, py);
                }
            } else {
                let f = 0;
                for (let c = 0; c < columns && f < n; ++c) {
                    const end = Math.min(n, Math.ceil((c + 1) / columns * duration * s.rate) + 1);
                    let a = Infinity, b = -Infinity;
                    for (; f < end; ++f) { const v = s.values[f]; if (v < a) a = v; if (v > b) b = v; }
                    if (c) g.lineTo(x0 + c, y(a)); else g.moveTo(x0 + c, y(a));
                    g.lineTo(x0 + c, y(b));
                }
            }
            g.stroke();
        }
        g.globalAlpha = 1;
        g.lineWidth = 1;
        g.fillStyle = '#222';
        if (track.borders.length <= (x1 - x0) / 3)
            track.borders.forEach((t, a) => { g.beginPath(); g.arc(this.x(t), y(track.borderValues[a]), 2.2, 0, 2 * Math.PI); g.fill(); });
        this.place(this.view.time);
    }

    place(time) { if (this.series) this.playhead.style.left = `${this.x(time)}px`; }
}

// ---- the page -------------------------------------------------------------

class View {
    constructor(data, motions) {
        this.data = data;
        this.motions = motions;
        this.duration = Math.max(0, ...motions.map(m => m.duration));
        this.time = 0;
        this.playing = false;
        this.speed = 1;
        this.selectedTrack = null;
        this.fileTable();
        this.scene = null;
        try {
            this.scene = new Scene3D(document.getElementById('scene'), motions, { up: data.up, layout: data.layout });
            this.scene.onChange = () => this.requestRender();
            document.getElementById('message').textContent = '';
        } catch (e) {
            document.getElementById('message').textContent = `No 3D view: ${e.message}`;
            throw e;
        }
        this.timelines = motions.filter(m => m.script).map(m => new Timeline(this, m));
        this.curve = new CurvePanel(this);
        this.wire();
        this.setTime(0);
    }

    fileTable() {
        const body = document.querySelector('#files tbody');
        this.frameCells = [];
        for (const m of this.motions) {
            const row = document.createElement('tr');
            const cell = (text, cls) => { const td = document.createElement('td'); td.textContent = text; if (cls) td.className = cls; row.append(td); return td; };
            row.insertAdjacentHTML('beforeend', `<td><span class="swatch" style="background:${m.colour}"></span></td>`);
            cell(m.data.path || m.name, 'wrap').title = m.data.path;
            cell(m.role + (m.data.method ? ` (${m.data.method})` : ''));
            cell(`${m.frames}`, 'num');
            cell(`${+m.rate.toFixed(4)} fps`, 'num');
            cell(`${m.duration.toFixed(3)} s`, 'num');
            cell(`${m.kin.count} / ${m.kin.channelCount}`, 'num');
            this.frameCells.push(cell('0', 'num'));
            const e = m.data.error;
            cell(e ? `angles mean ${e.mean_angle.toFixed(3)}\u00b0, max ${e.max_angle.toFixed(3)}\u00b0; joint positions mean ${e.mean_position.toPrecision(4)} (${(100 * e.mean_position / e.height).toPrecision(3)}% of the size ${e.height.toPrecision(4)})` : '', 'wrap');
            body.append(row);
        }
    }

    wire() {
        const play = document.getElementById('play');
        play.addEventListener('click', () => this.toggle());
        const scrubber = document.getElementById('scrubber');
        scrubber.addEventListener('input', () => { this.pause(); this.setTime(scrubber.value / 1000 * this.duration); });
        document.getElementById('speed').addEventListener('change', e => { this.speed = +e.target.value; });
        const layout = document.getElementById('layout'), up = document.getElementById('up'), follow = document.getElementById('follow');
        layout.value = this.data.layout;
        up.value = this.data.up;
        layout.addEventListener('change', () => this.setLayout(layout.value));
        up.addEventListener('change', () => { this.scene.up = up.value; this.scene.placeFigures(); this.requestRender(); });
        follow.addEventListener('change', () => { this.scene.follow = follow.checked; this.requestRender(); });
        window.addEventListener('keydown', e => {
            if (e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement) return;
            if (e.key === ' ') { e.preventDefault(); this.toggle(); }
            const step = this.motions[0] ? 1 / this.motions[0].rate : 0;
            if (e.key === 'ArrowRight') { this.pause(); this.setTime(Math.min(this.duration, this.time + step)); }
            if (e.key === 'ArrowLeft') { this.pause(); this.setTime(Math.max(0, this.time - step)); }
        });
        let pending = 0;
        window.addEventListener('resize', () => {
            clearTimeout(pending);
            pending = setTimeout(() => {
                this.scene.resize();
                this.timelines.forEach(t => t.draw());
                this.curve.draw();
                this.requestRender();
            }, 100);
        });
        this.rendered = 0;
        const tick = now => {
            if (this.playing) {
                const dt = this.last === undefined ? 0 : (now - this.last) / 1000;
                let t = this.time + dt * this.speed;
                if (t > this.duration) t = this.duration > 0 ? t % this.duration : 0;
                this.setTime(t);
            }
            this.last = now;
            if (this.dirty) {
                this.scene.render();
                this.rendered++;
                this.dirty = false;
            }
            requestAnimationFrame(tick);
        };
        requestAnimationFrame(tick);
    }

    setLayout(value) {
        document.getElementById('layout').value = value;
        this.scene.layout = value;
        this.scene.placeFigures();
        this.requestRender();
    }

    toggle() { if (this.playing) this.pause(); else this.play(); }
    play() { this.playing = true; this.last = undefined; document.getElementById('play').innerHTML = '&#10074;&#10074;'; }
    pause() { this.playing = false; document.getElementById('play').innerHTML = '&#9654;'; }
    requestRender() { this.dirty = true; }

    setTime(t) {
        this.time = t;
        this.motions.forEach((m, k) => {
            const f = m.frameAt(t);
            m.poseAt(f);
            this.frameCells[k].textContent = `${f}`;
        });
        document.getElementById('scrubber').value = this.duration > 0 ? Math.round(t / this.duration * 1000) : 0;
        document.getElementById('clock').textContent = `${t.toFixed(3)} s / ${this.duration.toFixed(3)} s`;
        const m0 = this.motions[0];
        document.getElementById('frame').textContent = m0 ? `frame ${m0.frame} / ${m0.frames - 1}` : '';
        this.timelines.forEach(tl => tl.place(t));
        this.curve.place(t);
        this.requestRender();
    }

    select(motion, row) {
        this.selectedTrack = { motion, track: row };
        const m = this.motions[motion], track = m.script.tracks[row];
        hal.selected = { motion, track: track.name };
        this.timelines.forEach(t => t.draw());
        this.curve.show(m, track);
    }
}

// ---- start ------------------------------------------------------------------

async function start() {
    // let the browser paint "Loading..." before the work
    await new Promise(resolve => requestAnimationFrame(() => setTimeout(resolve, 0)));
    hal.marks.painted = performance.now();
    const data = JSON.parse(document.getElementById('hal-data').textContent);
    hal.marks.parsed = performance.now();
    const motions = [];
    for (const [k, d] of data.motions.entries()) {
        motions.push(new Motion(d, k));
        await new Promise(resolve => setTimeout(resolve, 0));  // one motion at a time: the page stays responsive
    }
    hal.marks.decoded = performance.now();
    const view = new View(data, motions);
    hal.marks.view = performance.now();
    view.scene.render();
    Object.assign(hal, {
        view,
        three: THREE.REVISION,
        colours: motions.map(m => m.colour),
        motions: motions.map(m => ({ name: m.name, role: m.role, frames: m.frames, rate: m.rate, height: m.data.height,
                                     joints: m.kin.names, tracks: m.script ? m.script.tracks.map(t => t.name) : [] })),
        positions: (m, frame) => motions[m].positions(frame),
        setFrame: (m, frame) => { view.pause(); view.setTime(frame / motions[m].rate); view.scene.render(); return motions[m].frame; },
        setTime: t => { view.pause(); view.setTime(t); view.scene.render(); },
        play: () => view.play(),
        pause: () => view.pause(),
        frame: m => motions[m].frame,
        layout: () => view.scene.layout,
        setLayout: value => { view.setLayout(value); view.scene.render(); },
        screenBox: m => view.scene.screenBox(m),
        trackPoint: (m, name) => {
            const tl = view.timelines.find(t => t.motion.index === m);
            const row = tl ? tl.tracks.findIndex(t => t.name === name) : -1;
            return row >= 0 ? tl.point(row) : null;
        },
        curveBox: () => { const r = view.curve.canvas.getBoundingClientRect(); return { left: r.left, top: r.top, right: r.right, bottom: r.bottom }; },
        // frames drawn per second while playing, over `ms` milliseconds
        measureFps: ms => new Promise(resolve => {
            const before = view.rendered, t0 = performance.now();
            view.play();
            setTimeout(() => { const n = view.rendered - before; resolve(n / ((performance.now() - t0) / 1000)); }, ms);
        }),
    });
    hal.loadMs = performance.now();
    hal.ready = true;
}

start().catch(e => {
    hal.error = String(e && e.stack || e);
    document.getElementById('message').textContent = `hal view: ${e.message || e}`;
    console.error(e);
});
