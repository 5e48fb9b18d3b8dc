"""Study cases: corpora and dialog files as read from disk, the place book of one case,
and how a case is judged."""
