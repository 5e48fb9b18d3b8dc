"""What the commands print and measure besides the runs: the thesis-style report and
figure, the time to the first prompt, memory."""
