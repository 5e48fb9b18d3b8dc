"""The steps ``normalize`` runs on the words, one concept a module (the order is normalize's)."""
