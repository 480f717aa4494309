// A browser test of hal view (label browser, docs/view.md): makes a page,
// opens it in headless Chromium and checks what a person would see.
//
//   node view_test.mjs --hal HAL --dump HAL_VIEW_FK_DUMP --out DIR --name NAME
//        [--require FILE]... [--ref SPEC]... [--track NAME] -- VIEW_ARGUMENTS...
//
// Runs `hal VIEW_ARGUMENTS -o DIR/NAME.html`, then checks, in the page:
//   - no console error, no exception, no failed request, and no request for
//     anything but the page itself (it must open offline);
//   - the joint positions the page computes (window.hal.positions) on 5
//     frames of each motion, against hal's own forward kinematics
//     (hal_view_fk_dump), within 1e-4 of the skeleton's size; one --ref SPEC
//     per motion of the page, in its order: compile:SCRIPT.hal (hal compile
//     writes a BVH, dumped), bvh:FILE, amc:FILE:ASF, amc-roundtrip:FILE:ASF;
//   - a click on a track's row of the timeline (--track NAME, default: the
//     first track with atoms) selects it and draws its curve: pixels of each
//     curve's colour in the curve panel (the compiled curve, and the original
//     capture's for a round trip);
//   - the figures are drawn: pixels of each motion's bone colour inside the
//     box where its joints project (motions side by side).
// Screenshots go to DIR: NAME.png (the 3D view as the page opens it),
// NAME.side.png (side by side, what is checked), NAME.curve.png,
// NAME.page.png (the whole page). Exit status 0 pass, 1 fail, 77 skipped
// (a --require file is absent), 2 usage.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { launch, open, readPng, countShades } from './chromium.mjs';

const args = process.argv.slice(2);
const o = { require: [], ref: [] };
let view = null;
for (let i = 0; i < args.length; ++i) {
    const a = args[i];
    if (a === '--') { view = args.slice(i + 1); break; }
    const key = a.replace(/^--/, '');
    if (!['hal', 'dump', 'out', 'name', 'require', 'ref', 'track'].includes(key) || i + 1 >= args.length) {
        process.stderr.write(`view_test.mjs: bad argument '${a}'\n`);
        process.exit(2);
    }
    if (Array.isArray(o[key])) o[key].push(args[++i]); else o[key] = args[++i];
}
if (!o.hal || !o.dump || !o.out || !o.name || !view) {
    process.stderr.write('usage: node view_test.mjs --hal HAL --dump DUMP --out DIR --name NAME [--require FILE]... [--ref SPEC]... [--track NAME] -- VIEW_ARGUMENTS...\n');
    process.exit(2);
}
for (const file of o.require)
    if (!fs.existsSync(file)) {
        console.log(`skipped: ${file} is not there (the corpus: HAL_MOCAP_DIR)`);
        process.exit(77);
    }

const failures = [];
const fail = message => { failures.push(message); console.log(`FAIL: ${message}`); };
fs.mkdirSync(o.out, { recursive: true });
const out = name => path.join(o.out, `${o.name}${name}`);

function run(program, argv) {
    const r = spawnSync(program, argv, { encoding: 'utf8', maxBuffer: 1 << 30 });
    if (r.status !== 0) throw new Error(`${path.basename(program)} ${argv.join(' ')}: exit ${r.status}\n${r.stderr}`);
    return r;
}

// hal's positions: Map frame -> Map joint -> [x, y, z], and the skeleton's size.
function reference(spec, k) {
    const [kind, file, asf] = spec.split(':');
    const csv = out(`.ref${k}.csv`);
    if (kind === 'compile') {
        const bvh = out(`.ref${k}.bvh`);
        run(o.hal, ['compile', file, '-o', bvh]);
        run(o.dump, [bvh, '-o', csv]);
    } else if (kind === 'bvh') run(o.dump, [file, '-o', csv]);
    else if (kind === 'amc' || kind === 'amc-roundtrip') run(o.dump, [file, '--asf', asf, ...(kind === 'amc' ? [] : ['--roundtrip']), '-o', csv]);
    else throw new Error(`unknown --ref '${spec}'`);
    const lines = fs.readFileSync(csv, 'utf8').trim().split('\n');
    const height = Number(lines[0].replace('# height ', ''));
    const frames = new Map();
    for (const line of lines.slice(2)) {
        const [f, joint, x, y, z] = line.split(',');
        if (!frames.has(+f)) frames.set(+f, []);
        frames.get(+f).push({ joint, p: [+x, +y, +z] });
    }
    return { height, frames };
}

const page_file = out('.html');
let browser;
try {
    const made = run(o.hal, [...view, '-o', page_file]);
    console.log(`hal ${view.join(' ')}: ${(fs.statSync(page_file).size / 1e6).toFixed(2)} MB${made.stderr ? `\n${made.stderr}` : ''}`);
    const refs = o.ref.map(reference);

    browser = await launch();
    const { page, problems } = await open(browser.context, page_file);
    const motions = await page.evaluate(() => window.hal.motions);
    console.log(`page ready in ${(await page.evaluate(() => window.hal.loadMs)).toFixed(0)} ms: ${motions.map(m => `${m.name} (${m.role}, ${m.frames} frames, ${m.joints.length} joints)`).join('; ')}`);
    if (motions.length !== refs.length) fail(`the page shows ${motions.length} motions, the test expects ${refs.length}`);

    // 1. joint positions on 5 frames of each motion
    for (const [m, ref] of refs.entries()) {
        const motion = motions[m];
        if (!motion) break;
        if (ref.frames.size !== motion.frames) fail(`motion ${m}: ${motion.frames} frames in the page, ${ref.frames.size} in hal's`);
        const n = motion.frames;
        const chosen = [...new Set([0, Math.round((n - 1) / 4), Math.round((n - 1) / 2), Math.round(3 * (n - 1) / 4), n - 1])];
        let worst = 0, where = '';
        for (const f of chosen) {
            const ours = await page.evaluate(([m, f]) => window.hal.positions(m, f), [m, f]);
            const theirs = ref.frames.get(f) || [];
            if (theirs.length !== ours.length) { fail(`motion ${m} frame ${f}: ${ours.length} joints in the page, ${theirs.length} in hal's`); continue; }
            theirs.forEach(({ joint, p }, j) => {
                if (motion.joints[j] !== joint) fail(`motion ${m}: joint ${j} is '${motion.joints[j]}' in the page, '${joint}' in hal's`);
                const d = Math.hypot(ours[j][0] - p[0], ours[j][1] - p[1], ours[j][2] - p[2]);
                if (!(d <= worst)) { worst = d; where = `frame ${f}, ${joint}`; }
            });
        }
        const ok = worst <= 1e-4 * ref.height;
        console.log(`positions: motion ${m} (${motion.name}, ${motion.role}), frames ${chosen.join(' ')}: max distance ${worst.toExponential(3)} = ${(worst / ref.height).toExponential(2)} of the size ${ref.height.toPrecision(6)} (${where})${ok ? '' : ' > 1e-4'}`);
        if (!ok) fail(`motion ${m}: the page's joint positions are ${worst} from hal's (${where}), more than 1e-4 x ${ref.height}`);
    }

    // 2. a click on a track shows its curve
    const withScript = motions.findIndex(m => m.tracks.length > 0);
    if (withScript < 0) fail('no motion has a timeline');
    else {
        const track = o.track || await page.evaluate(m => {
            const tracks = window.hal.view.motions[m].script.tracks;
            return (tracks.find(t => t.frames.length > 1) || tracks[0]).name;
        }, withScript);
        const point = await page.evaluate(([m, t]) => window.hal.trackPoint(m, t), [withScript, track]);
        if (!point) fail(`no row for track '${track}'`);
        else {
            await page.mouse.click(point.x, point.y);
            const selected = await page.evaluate(() => window.hal.selected);
            const curve = await page.evaluate(() => window.hal.curve);
            if (!selected || selected.track !== track || selected.motion !== withScript) fail(`clicking '${track}' selected ${JSON.stringify(selected)}`);
            const expected = await page.evaluate(m => window.hal.view.motions[m].data.reference >= 0 ? 2 : 1, withScript);
            if (!curve || curve.track !== track || curve.series.length !== expected) fail(`the curve panel shows ${JSON.stringify(curve)}, expected ${expected} curves of '${track}'`);
            else {
                const shot = await page.locator('#curve-canvas').screenshot({ path: out('.curve.png') });
                const png = readPng(shot);
                for (const s of curve.series) {
                    const n = countShades(png, { left: 0, top: 0, right: png.width, bottom: png.height }, s.colour);
                    console.log(`curve: '${track}' ${s.label} (${s.colour}): ${n} pixels of its colour`);
                    if (n < 100) fail(`the curve '${s.label}' of '${track}' is not drawn (${n} pixels of ${s.colour})`);
                }
            }
        }
    }

    // 3. the figures are drawn where their joints project
    const picture = async (layout, file) => {
        await page.evaluate(l => { window.scrollTo(0, 0); window.hal.setLayout(l); }, layout);
        const ratio = await page.evaluate(() => window.devicePixelRatio || 1);
        await page.evaluate(() => { const h = window.hal; h.setFrame(0, Math.round((h.motions[0].frames - 1) / 2)); });
        const shot = await page.screenshot({ path: file });
        return { png: readPng(shot), ratio };
    };
    const layout = await page.evaluate(() => window.hal.layout());
    await picture(layout, out('.png'));
    const { png, ratio } = await picture('side', out('.side.png'));
    for (const [m, motion] of motions.entries()) {
        const box = await page.evaluate(m => window.hal.screenBox(m), m);
        const grown = { left: box.left - 8, top: box.top - 8, right: box.right + 8, bottom: box.bottom + 8 };
        const colour = await page.evaluate(m => window.hal.colours[m], m);
        const n = countShades(png, grown, colour, ratio);
        const area = (grown.right - grown.left) * (grown.bottom - grown.top);
        console.log(`figure: motion ${m} (${motion.name}) in ${colour}: ${n} pixels of its colour in its box ${Math.round(grown.left)},${Math.round(grown.top)} - ${Math.round(grown.right)},${Math.round(grown.bottom)}`);
        if (!(area > 400) || n < 300) fail(`motion ${m}'s figure is not drawn (${n} pixels of ${colour} in a box of ${Math.round(area)} px)`);
    }
    await page.evaluate(l => window.hal.setLayout(l), layout);
    await page.screenshot({ path: out('.page.png'), fullPage: true });
    for (const p of problems) fail(p);
} catch (e) {
    fail(String(e && e.stack || e));
} finally {
    if (browser) await browser.close();
}
console.log(failures.length ? `${o.name}: ${failures.length} failed checks` : `${o.name}: passed`);
process.exit(failures.length ? 1 : 0);
