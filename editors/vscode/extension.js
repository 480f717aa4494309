// Starts `hal lsp` for .hal files (docs/editors.md). The grammar and the
// language are declared in package.json; everything else is the server's.
'use strict';
const vscode = require('vscode');
const { LanguageClient } = require('vscode-languageclient/node');

let client;

exports.activate = function (context) {
  const command = vscode.workspace.getConfiguration('hal').get('path') || 'hal';
  client = new LanguageClient('hal', 'hal lsp', { command, args: ['lsp'] },
                              { documentSelector: [{ scheme: 'file', language: 'hal' }] });
  context.subscriptions.push(client);
  return client.start();
};

exports.deactivate = function () {
  return client ? client.stop() : undefined;
};
