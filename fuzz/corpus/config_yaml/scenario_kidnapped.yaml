slam: {kidnap_search: true}
