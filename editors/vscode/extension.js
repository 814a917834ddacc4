// Starts `gkdsl lsp` for .gk files; everything else is the server's.
"use strict";

const vscode = require("vscode");
const { LanguageClient } = require("vscode-languageclient/node");

let client;

function activate(context) {
  const config = vscode.workspace.getConfiguration("gkdsl");
  const [command, ...args] = config.get("command", ["gkdsl", "lsp"]);
  const serverOptions = { command, args };
  const clientOptions = {
    documentSelector: [{ scheme: "file", language: "gk" }],
    initializationOptions: {
      set: config.get("set", {}), maxStates: config.get("maxStates"),
      importPath: config.get("importPath", []),
    },
    // settings changes reach the server as workspace/didChangeConfiguration
    synchronize: { configurationSection: "gkdsl" },
  };
  client = new LanguageClient("gkdsl", "gkdsl", serverOptions, clientOptions);
  context.subscriptions.push(client);
  return client.start();
}

function deactivate() {
  return client ? client.stop() : undefined;
}

module.exports = { activate, deactivate };
