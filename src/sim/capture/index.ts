/** Captured motion in the scene model: CSV import/export and the generator as plain data. */
export * from './csv-import';
export * from './generator-spec';
