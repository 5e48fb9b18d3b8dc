"""Words before parsing: the lexicon, normalising and typos, the spaCy pipeline."""
