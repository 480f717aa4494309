// Headless Chromium for the browser tests and the tools that measure or
// picture hal view's pages: Debian's /usr/bin/chromium driven by
// playwright-core (the npm package, pinned by .ci/install-deps in
// ~/.cache/hal/node, found through NODE_PATH), with the flags known to work
// on these machines and a new, empty profile. Also a PNG reader for the
// screenshots (8-bit RGB or RGBA, not interlaced: what Chromium writes).
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import zlib from 'node:zlib';
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);

export const FLAGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
                      '--disable-background-networking', '--disable-component-update', '--disable-sync'];

// { context, close }: a persistent context on a fresh --user-data-dir (removed by close).
export async function launch({ executable = process.env.HAL_CHROMIUM || '/usr/bin/chromium', viewport = { width: 1280, height: 900 } } = {}) {
    const { chromium } = require('playwright-core');
    const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'hal-chromium-'));
    const context = await chromium.launchPersistentContext(profile, { executablePath: executable, headless: true, viewport, args: FLAGS });
    return {
        context,
        close: async () => { await context.close(); fs.rmSync(profile, { recursive: true, force: true }); },
    };
}

// Opens `file` in a new page, recording what went wrong: console errors,
// uncaught exceptions, failed requests, and requests for anything but the
// page itself and data: or blob: URLs (the page must need no network).
export async function open(context, file, { timeout = 120000 } = {}) {
    const page = await context.newPage();
    const problems = [];
    const url = new URL(`file://${path.resolve(file)}`).href;
    page.on('console', m => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
    page.on('pageerror', e => problems.push(`exception: ${e.message}`));
    page.on('requestfailed', r => problems.push(`failed request: ${r.url().slice(0, 120)} (${r.failure()?.errorText})`));
    page.on('request', r => {
        const u = r.url();
        if (u !== url && !u.startsWith('data:') && !u.startsWith('blob:')) problems.push(`request: ${u.slice(0, 120)}`);
    });
    await page.goto(url);
    await page.waitForFunction(() => window.hal && (window.hal.ready || window.hal.error), null, { timeout });
    const error = await page.evaluate(() => window.hal.error);
    if (error) problems.push(`page: ${error}`);
    return { page, problems };
}

export function readPng(buffer) {
    if (buffer.readUInt32BE(0) !== 0x89504e47) throw new Error('not a PNG');
    let at = 8, width = 0, height = 0, type = 0;
    const data = [];
    while (at < buffer.length) {
        const length = buffer.readUInt32BE(at), kind = buffer.toString('latin1', at + 4, at + 8);
        const body = buffer.subarray(at + 8, at + 8 + length);
        if (kind === 'IHDR') {
            width = body.readUInt32BE(0); height = body.readUInt32BE(4);
            type = body[9];
            if (body[8] !== 8 || (type !== 2 && type !== 6) || body[12] !== 0) throw new Error('unsupported PNG');
        } else if (kind === 'IDAT') data.push(body);
        at += 12 + length;
    }
    const raw = zlib.inflateSync(Buffer.concat(data));
    const bpp = type === 6 ? 4 : 3, stride = width * bpp;
    const rgba = new Uint8Array(width * height * 4);
    let previous = new Uint8Array(stride), row = new Uint8Array(stride);
    for (let y = 0; y < height; ++y) {
        const filter = raw[y * (stride + 1)], line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
        for (let i = 0; i < stride; ++i) {
            const a = i >= bpp ? row[i - bpp] : 0, b = previous[i], c = i >= bpp ? previous[i - bpp] : 0;
            let v = line[i];
            if (filter === 1) v += a;
            else if (filter === 2) v += b;
            else if (filter === 3) v += (a + b) >> 1;
            else if (filter === 4) {
                const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
                v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
            }
            row[i] = v & 255;
        }
        for (let x = 0; x < width; ++x) {
            rgba[4 * (y * width + x)] = row[x * bpp];
            rgba[4 * (y * width + x) + 1] = row[x * bpp + 1];
            rgba[4 * (y * width + x) + 2] = row[x * bpp + 2];
            rgba[4 * (y * width + x) + 3] = bpp === 4 ? row[x * bpp + 3] : 255;
        }
        [previous, row] = [row, previous];
    }
    return { width, height, rgba };
}

// Is the pixel a shade of `colour` ('#rrggbb')? Lit and shaded surfaces of
// one colour are multiples k*c of it (the lighting scales all three
// channels alike); greys and the other palette colours are not.
export function shadeOf(colour) {
    const c = [1, 3, 5].map(i => parseInt(colour.slice(i, i + 2), 16));
    const cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    return (r, g, b) => {
        const k = (r * c[0] + g * c[1] + b * c[2]) / cc;
        if (k < 0.3 || k > 1.4) return false;
        const d = Math.hypot(r - k * c[0], g - k * c[1], b - k * c[2]);
        return d <= 0.1 * k * Math.sqrt(cc) + 6;
    };
}

// How many pixels of `png` inside box (CSS pixels, scaled by `ratio`) are shades of colour.
export function countShades(png, box, colour, ratio = 1) {
    const match = shadeOf(colour);
    const x0 = Math.max(0, Math.floor(box.left * ratio)), x1 = Math.min(png.width, Math.ceil(box.right * ratio));
    const y0 = Math.max(0, Math.floor(box.top * ratio)), y1 = Math.min(png.height, Math.ceil(box.bottom * ratio));
    let n = 0;
    for (let y = y0; y < y1; ++y)
        for (let x = x0; x < x1; ++x) {
            const i = 4 * (y * png.width + x);
            if (match(png.rgba[i], png.rgba[i + 1], png.rgba[i + 2])) ++n;
        }
    return n;
}
