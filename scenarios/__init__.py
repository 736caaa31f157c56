"""Shipped SUMO scenarios (networks, demand, configs) and the scenario generator."""
