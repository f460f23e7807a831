"""TextWorld CookingWorld ("tw-cooking") behind the environment contract."""
