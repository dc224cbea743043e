# validate/: filled by its issue.
