//! PNG files of images, with the `png` crate.

use super::raster::RgbImage;

/// The PNG file of `image`: 8-bit RGB, the encoder's default compression and adaptive
/// filtering; the same image always gives the same bytes. The image must not be empty.
pub fn png_bytes(image: &RgbImage) -> Vec<u8> {
    let mut bytes = Vec::new();
    let mut encoder = png::Encoder::new(&mut bytes, image.width, image.height);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder
        .write_header()
        .and_then(|mut writer| writer.write_image_data(&image.pixels))
        .expect("a PNG of a non-empty image with its pixels encodes into memory");
    bytes
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pixels_survive_the_round_trip() {
        let image = RgbImage {
            width: 3,
            height: 2,
            pixels: (0..18).map(|k| k * 14).collect(),
        };
        let bytes = png_bytes(&image);
        let decoder = png::Decoder::new(std::io::Cursor::new(&bytes));
        let mut reader = decoder.read_info().unwrap();
        let mut buffer = vec![0; reader.output_buffer_size().unwrap()];
        let info = reader.next_frame(&mut buffer).unwrap();
        assert_eq!((info.width, info.height), (3, 2));
        assert_eq!(info.color_type, png::ColorType::Rgb);
        assert_eq!(&buffer[..info.buffer_size()], &image.pixels[..]);
    }
}
