// hal view's load time and frame rate in headless Chromium (docs/view.md,
// "Measured"): on the largest corpus capture (cmu-amc/135/135_04.amc, 1,316
// frames x 62 DOFs), on it with --roundtrip, and on a generated 10-minute
// capture (the same AMC repeated to 72,000 frames at 120 fps, written to a
// temporary folder and removed after).
//
//   NODE_PATH=~/.cache/hal/node/node_modules node tools/view_timing.mjs [BUILD_DIR] [RUNS]
//
// For each page, RUNS times (default 3; the median is printed): hal view's
// own time and the page's size; the load time (window.hal.loadMs:
// navigation start to the first frame drawn, every timeline drawn) and its
// parts (window.hal.marks); the longest task the main thread ran while
// loading (PerformanceObserver 'longtask': how long the page could not
// answer); the frame rate while playing at speed 1 for 5 s
// (window.hal.measureFps); the JS heap after loading. Chromium is launched
// as the browser tests launch it (tests/browser/chromium.mjs), software
// WebGL (--disable-gpu), viewport 1280 x 900.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { launch, open } from '../tests/browser/chromium.mjs';

const build = process.argv[2] || 'build';
const runs = Number(process.argv[3] || 3);
const hal = path.join(build, 'hal');
const mocap = process.env.HAL_MOCAP_DIR || '../shared/mocap';
const amc = path.join(mocap, 'cmu-amc/135/135_04.amc'), asf = path.join(mocap, 'cmu-amc/135/135.asf');
for (const f of [hal, amc, asf]) if (!fs.existsSync(f)) { console.error(`view_timing.mjs: ${f} is not there`); process.exit(2); }

const work = fs.mkdtempSync(path.join(os.tmpdir(), 'hal-view-timing-'));

// The AMC repeated to `frames` frames: its header, then its frames in a loop, renumbered.
function repeatAmc(source, frames, out) {
    const lines = fs.readFileSync(source, 'latin1').split(/\r?\n/);
    const first = lines.findIndex(l => /^\d+\s*$/.test(l));
    const header = lines.slice(0, first), blocks = [];
    for (let i = first; i < lines.length; ++i) {
        if (/^\d+\s*$/.test(lines[i])) blocks.push([]);
        else if (lines[i].trim()) blocks[blocks.length - 1].push(lines[i]);
    }
    const fd = fs.openSync(out, 'w');
    fs.writeSync(fd, header.join('\n') + '\n');
    for (let f = 0; f < frames; ++f) fs.writeSync(fd, `${f + 1}\n${blocks[f % blocks.length].join('\n')}\n`);
    fs.closeSync(fd);
    return blocks.length;
}
const long = path.join(work, '135_04_x10min.amc');
const period = repeatAmc(amc, 72000, long);

const cases = [
    { name: `135_04.amc (${period} frames)`, args: ['view', amc, '--asf', asf] },
    { name: '135_04.amc --roundtrip', args: ['view', amc, '--asf', asf, '--roundtrip'] },
    { name: '10 minutes (72,000 frames)', args: ['view', long, '--asf', asf] },
    { name: '10 minutes, --no-analysis', args: ['view', long, '--asf', asf, '--no-analysis'] },
];

const median = xs => { const s = [...xs].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };
const browser = await launch();
await browser.context.addInitScript(() => {
    window.__longest = 0;
    new PerformanceObserver(list => {
        for (const e of list.getEntries()) window.__longest = Math.max(window.__longest, e.duration);
    }).observe({ type: 'longtask', buffered: true });
});
const rows = [];
try {
    for (const c of cases) {
        const page_file = path.join(work, 'page.html');
        const t0 = process.hrtime.bigint();
        const made = spawnSync(hal, [...c.args, '-o', page_file], { encoding: 'utf8' });
        const halSeconds = Number(process.hrtime.bigint() - t0) / 1e9;
        if (made.status !== 0) throw new Error(`hal ${c.args.join(' ')}: ${made.stderr}`);
        const size = fs.statSync(page_file).size;
        const results = [];
        for (let r = 0; r < runs; ++r) {
            const { page, problems } = await open(browser.context, page_file, { timeout: 600000 });
            if (problems.length) throw new Error(`${c.name}: ${problems.join('; ')}`);
            const loaded = await page.evaluate(() => ({ load: window.hal.loadMs, marks: window.hal.marks, longest: window.__longest,
                                                        heap: performance.memory ? performance.memory.usedJSHeapSize : 0 }));
            const fps = await page.evaluate(() => window.hal.measureFps(5000));
            results.push({ ...loaded, fps });
            await page.close();
        }
        const row = {
            name: c.name, halSeconds, size,
            load: median(results.map(r => r.load)), fps: median(results.map(r => r.fps)),
            longest: median(results.map(r => r.longest)), heap: median(results.map(r => r.heap)),
            three: median(results.map(r => r.marks.module)), data: median(results.map(r => r.marks.decoded - r.marks.painted)),
            view: median(results.map(r => r.marks.view - r.marks.decoded)),
            all: results.map(r => `${r.load.toFixed(0)} ms, ${r.fps.toFixed(1)} fps`).join('; '),
        };
        rows.push(row);
        console.error(`${c.name}: ${row.all}`);
    }
} finally {
    await browser.close();
    fs.rmSync(work, { recursive: true, force: true });
}
const load = os.loadavg()[0];
console.log(`Chromium ${spawnSync(process.env.HAL_CHROMIUM || '/usr/bin/chromium', ['--version'], { encoding: 'utf8' }).stdout.trim()}, ${runs} runs each (median), ${os.cpus().length} cores, load average ${load.toFixed(1)} at the end\n`);
console.log('| page | hal view | page size | load | of which three.js | data | scene, timelines | longest task | frame rate | JS heap |');
console.log('|---|---|---|---|---|---|---|---|---|---|');
for (const r of rows)
    console.log(`| ${r.name} | ${r.halSeconds.toFixed(2)} s | ${(r.size / 1e6).toFixed(1)} MB | ${(r.load / 1000).toFixed(2)} s | ${(r.three / 1000).toFixed(2)} s | ` +
                `${(r.data / 1000).toFixed(2)} s | ${(r.view / 1000).toFixed(2)} s | ${(r.longest / 1000).toFixed(2)} s | ${r.fps.toFixed(0)} fps | ${(r.heap / 1e6).toFixed(0)} MB |`);
