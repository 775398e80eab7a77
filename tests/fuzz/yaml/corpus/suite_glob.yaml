scenarios: "*/redlight_*.yaml"
