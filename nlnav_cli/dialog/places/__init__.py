"""Places: the knowledge base of named poses, the other names a place goes by, and a name
taken back."""
