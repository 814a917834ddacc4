"""The language server: an editor front end over the language and analysis stages."""
