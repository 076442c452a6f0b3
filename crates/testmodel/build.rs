fn main() {
    fmi2_export::build_support::export_only_fmi_symbols();
}
