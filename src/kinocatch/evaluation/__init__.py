"""Evaluating methods: Table I statistics with bootstrap intervals, and the sensitivity sweep."""
