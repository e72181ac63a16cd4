"""Skills: the registry (entry-point group ``semmem.skills``) and the skills themselves."""
