"""homebot.knowledge."""
