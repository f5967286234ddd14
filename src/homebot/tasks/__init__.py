"""homebot.tasks."""
