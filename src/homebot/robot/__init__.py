"""homebot.robot."""
