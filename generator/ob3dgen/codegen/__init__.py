"""Shared by every renderer: the words of a name and their case changes, the one
jinja environment, and values written as a person reads them."""
