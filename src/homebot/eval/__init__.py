"""homebot.eval."""
