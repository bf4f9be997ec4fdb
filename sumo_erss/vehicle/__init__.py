"""Vehicle models and controllers: the ego's bicycle model, path/speed tracking, platoons."""
