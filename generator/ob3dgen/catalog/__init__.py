"""The message catalog: every phrase more than one target prints, declared once
(messages.yaml) and rendered by each target's messages.py."""
