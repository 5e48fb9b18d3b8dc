"""Names given to places: the place here named, a known place given another name."""
