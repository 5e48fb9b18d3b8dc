"""Dialog: the session core (Session.handle(line) -> Reply), the knowledge base, questions."""
