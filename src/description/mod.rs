//! `modelDescription.xml` and `documentation/index.html`, written from a model's variable table.
