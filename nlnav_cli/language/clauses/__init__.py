"""One clause at a time: symbols, command blocks, counts and the frames they give."""
