"""homebot.planning."""
