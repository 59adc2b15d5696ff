// libFuzzer target: the Spectra reader and validate() on arbitrary text.
#include "spec/spectra/spectra_reader.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    gr1x::fuzz::expect_clean([&] {
        const gr1x::Gr1Spec spec = gr1x::spectra::parse_spectra(gr1x::fuzz::as_text(data, size), "f.spectra");
        gr1x::validate(spec, true);
    });
    return 0;
}
