"""UI: prompt-toolkit REPL, piped mode and rich rendering over the dialog core."""
