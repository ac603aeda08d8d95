"""The review workflow of model versions: states and transitions, comments, the inbox, version diffs."""
