"""Talk beside the route: chat and thanks, asides that say nothing of the way."""
