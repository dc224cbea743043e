# ci/: filled by its issue.
