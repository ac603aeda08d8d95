"""The model description document of a model version (§9.1 B) and its attachments."""
