"""What the targets render, worked out once from the model: the field plans, the
validation plan, and sample files for the generated unit tests."""
