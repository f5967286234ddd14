"""homebot.viz."""
