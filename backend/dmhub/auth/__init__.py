"""Accounts, browser sessions, API tokens and the permission machinery every router uses (see README.md)."""
