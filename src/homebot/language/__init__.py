"""homebot.language."""
