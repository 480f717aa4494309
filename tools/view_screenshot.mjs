// A screenshot of a hal view page, for README (tools/make_readme_figures.sh):
// opens PAGE.html in headless Chromium as the browser tests do
// (tests/browser/chromium.mjs), selects TRACK of the first motion with a
// timeline, shows the frame at FRACTION of the motion, and writes the whole
// page as OUT.png.
//
//   NODE_PATH=~/.cache/hal/node/node_modules node tools/view_screenshot.mjs PAGE.html TRACK FRACTION OUT.png
import { launch, open } from '../tests/browser/chromium.mjs';

const [file, track, fraction, out] = process.argv.slice(2);
if (!out) {
    console.error('usage: node tools/view_screenshot.mjs PAGE.html TRACK FRACTION OUT.png');
    process.exit(2);
}
const browser = await launch({ viewport: { width: 1200, height: 800 } });
let status = 0;
try {
    const { page, problems } = await open(browser.context, file);
    if (problems.length) throw new Error(problems.join('; '));
    const motion = await page.evaluate(() => window.hal.motions.findIndex(m => m.tracks.length > 0));
    const point = await page.evaluate(([m, t]) => window.hal.trackPoint(m, t), [motion, track]);
    if (!point) throw new Error(`no track '${track}' in the page`);
    await page.mouse.click(point.x, point.y);
    await page.evaluate(f => { const h = window.hal; h.setFrame(0, Math.round(f * (h.motions[0].frames - 1))); window.scrollTo(0, 0); },
                        Number(fraction));
    await page.screenshot({ path: out, fullPage: true });
} catch (e) {
    console.error(`view_screenshot.mjs: ${e.message || e}`);
    status = 1;
} finally {
    await browser.close();
}
process.exit(status);
