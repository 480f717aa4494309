// Loads a BVH file with three.js's BVHLoader, outside a browser.
//
//   node threejs_load.mjs FILE.bvh
//
// three is found as Node finds packages for require() (node_modules folders
// above this script, then NODE_PATH); the interop tests set NODE_PATH to the
// build's node/node_modules. The file is decoded as FileLoader does in a
// browser (UTF-8, a BOM dropped) and given to BVHLoader.parse(). Exit status 1
// if the loader calls console.error or console.warn or throws, or the result
// has no bones; otherwise prints the number of bones and frames.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { pathToFileURL } from 'node:url';

const file = process.argv[2];
if (process.argv.length !== 3) {
	process.stderr.write('usage: node threejs_load.mjs FILE.bvh\n');
	process.exit(2);
}

// Count (and still show) every error and warning, from the moment three is imported.
const problems = [];
for (const kind of ['error', 'warn']) {
	const original = console[kind].bind(console);
	console[kind] = (...args) => {
		problems.push(kind);
		original(...args);
	};
}

let result;
try {
	const require = createRequire(import.meta.url);
	const loaderPath = require.resolve('three/examples/jsm/loaders/BVHLoader.js');
	const { BVHLoader } = await import(pathToFileURL(loaderPath).href);
	const text = new TextDecoder('utf-8').decode(readFileSync(file));
	result = new BVHLoader().parse(text);
} catch (e) {
	process.stderr.write(`threejs_load.mjs: ${file}: exception: ${e && e.stack ? e.stack : e}\n`);
	process.exit(1);
}

const bones = result.skeleton.bones.length;
// Every track has one key per frame (BVHLoader keys each joint on every frame).
const frames = result.clip.tracks.length ? result.clip.tracks[0].times.length : 0;
if (problems.length) {
	const errors = problems.filter((k) => k === 'error').length;
	process.stderr.write(`threejs_load.mjs: ${file}: ${errors} console.error and ` +
		`${problems.length - errors} console.warn call(s)\n`);
	process.exit(1);
}
if (bones === 0) {
	process.stderr.write(`threejs_load.mjs: ${file}: no bones\n`);
	process.exit(1);
}
console.log(`${file}: ${bones} bones, ${frames} frames`);
