"""Pydantic schemas shared by the API, CLI, runners, tasks and solver."""
