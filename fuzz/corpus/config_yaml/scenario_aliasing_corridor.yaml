compare: {threshold: 0.7}
