#!/usr/bin/env node
// The TextMate grammar through vscode-textmate and vscode-oniguruma (what VS
// Code uses): every token of a script with its scopes, one per line,
// "LINE:COLUMN TEXT<TAB>SCOPES" (1-based, scopes after source.hal; tokens
// of blanks and of no scope left out).
// usage: tokenize.js GRAMMAR SCRIPT [EXPECT]: prints it, or compares it with
// EXPECT (exit 1 and the first difference when they differ).
'use strict';
const fs = require('fs');
const path = require('path');
const vsctm = require('vscode-textmate');
const oniguruma = require('vscode-oniguruma');

const [grammarPath, scriptPath, expectPath] = process.argv.slice(2);
const wasm = fs.readFileSync(path.join(path.dirname(require.resolve('vscode-oniguruma')), 'onig.wasm')).buffer;

async function main() {
  await oniguruma.loadWASM(wasm);
  const registry = new vsctm.Registry({
    onigLib: Promise.resolve({
      createOnigScanner: (patterns) => new oniguruma.OnigScanner(patterns),
      createOnigString: (s) => new oniguruma.OnigString(s),
    }),
    loadGrammar: async () => vsctm.parseRawGrammar(fs.readFileSync(grammarPath, 'utf8'), grammarPath),
  });
  const grammar = await registry.loadGrammar('source.hal');
  const lines = fs.readFileSync(scriptPath, 'utf8').split('\n');
  let state = vsctm.INITIAL;
  const out = [];
  lines.forEach((line, i) => {
    const r = grammar.tokenizeLine(line, state);
    for (const t of r.tokens) {
      const text = line.substring(t.startIndex, t.endIndex);
      const scopes = t.scopes.slice(1);
      if (!scopes.length || !text.trim()) continue;
      out.push(`${i + 1}:${t.startIndex + 1} ${text}\t${scopes.join(' ')}`);
    }
    state = r.ruleStack;
  });
  const got = out.join('\n') + '\n';
  if (!expectPath) {
    process.stdout.write(got);
    return 0;
  }
  const want = fs.readFileSync(expectPath, 'utf8');
  if (got === want) return 0;
  const g = got.split('\n'), w = want.split('\n');
  for (let k = 0; k < Math.max(g.length, w.length); ++k)
    if (g[k] !== w[k]) {
      console.error(`${path.basename(scriptPath)}: first difference at token ${k + 1}:\n  got:  ${g[k]}\n  want: ${w[k]}`);
      break;
    }
  return 1;
}

main().then((status) => process.exit(status), (e) => { console.error(e); process.exit(2); });
