//! PNG bytes of an image in memory (the view exports and headless screenshots), through the
//! `image` crate.

/// `rgba` (`width × height` pixels, 8-bit RGBA rows from the top) as a PNG file's bytes.
pub fn encode_rgba(width: u32, height: u32, rgba: &[u8]) -> Result<Vec<u8>, String> {
    let image = image::RgbaImage::from_raw(width, height, rgba.to_vec())
        .ok_or_else(|| format!("{} bytes are not a {width}×{height} RGBA image", rgba.len()))?;
    let mut bytes = Vec::new();
    image::DynamicImage::ImageRgba8(image)
        .write_to(
            &mut std::io::Cursor::new(&mut bytes),
            image::ImageFormat::Png,
        )
        .map_err(|e| format!("cannot encode the image as PNG: {e}"))?;
    Ok(bytes)
}

/// An egui image (a window screenshot) as PNG.
pub fn encode(image: &egui::ColorImage) -> Result<Vec<u8>, String> {
    let rgba: Vec<u8> = image.pixels.iter().flat_map(|p| p.to_array()).collect();
    encode_rgba(image.width() as u32, image.height() as u32, &rgba)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_image_survives_encoding() {
        let pixels = vec![
            egui::Color32::from_rgb(255, 0, 0),
            egui::Color32::from_rgb(0, 255, 0),
            egui::Color32::from_rgba_unmultiplied(0, 0, 255, 255),
            egui::Color32::from_gray(7),
            egui::Color32::WHITE,
            egui::Color32::BLACK,
        ];
        let bytes = encode(&egui::ColorImage::new([3, 2], pixels.clone())).unwrap();
        let decoded = image::load_from_memory(&bytes).unwrap().to_rgba8();
        assert_eq!(decoded.dimensions(), (3, 2));
        let expected: Vec<u8> = pixels.iter().flat_map(|p| p.to_array()).collect();
        assert_eq!(decoded.as_raw(), &expected);
    }

    #[test]
    fn a_buffer_of_the_wrong_size_is_refused() {
        let error = encode_rgba(2, 2, &[0; 15]).unwrap_err();
        assert_eq!(error, "15 bytes are not a 2×2 RGBA image");
    }
}
